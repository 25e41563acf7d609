// orientedGap, the pair search's cheap lower bound, against the exact distance of two boxes:
// hand-computed face, corner and crossing-edge cases, and random boxes against the least
// vertex-to-box and edge-to-edge distance (where two separated boxes come closest).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <random>

#include "varplan/kit/spatial/bounding_box.h"

namespace varplan {
namespace {

struct PosedBox {
  Aabb box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();

  std::array<Eigen::Vector3d, 8> corners() const {
    std::array<Eigen::Vector3d, 8> out;
    for (int i = 0; i < 8; ++i) {
      out[std::size_t(i)] =
          pose * Eigen::Vector3d(i & 1 ? box.hi.x() : box.lo.x(), i & 2 ? box.hi.y() : box.lo.y(),
                                 i & 4 ? box.hi.z() : box.lo.z());
    }
    return out;
  }
  double distanceTo(const Eigen::Vector3d& point) const {
    const Eigen::Vector3d local = pose.inverse() * point;
    return (local - local.cwiseMax(box.lo).cwiseMin(box.hi)).norm();
  }
};

/** Whether the segment [p, q] meets the posed box (slab clipping in the box's frame). */
bool segmentMeets(const PosedBox& posed, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d from = posed.pose.inverse() * p, along = posed.pose.inverse() * q - from;
  double enter = 0.0, leave = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(along[k]) < 1e-15) {
      if (from[k] < posed.box.lo[k] || from[k] > posed.box.hi[k]) return false;
      continue;
    }
    double t0 = (posed.box.lo[k] - from[k]) / along[k], t1 = (posed.box.hi[k] - from[k]) / along[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return enter <= leave;
}

/** The twelve edges of a box, as pairs of corner indices. */
template <typename Visit>
void forEachEdge(Visit&& visit) {
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (!(i & bit)) visit(std::size_t(i), std::size_t(i | bit));
    }
  }
}

/** Two boxes meet where an edge of one meets the other (one inside the other included). */
bool overlap(const PosedBox& a, const PosedBox& b) {
  bool meets = false;
  const auto ca = a.corners(), cb = b.corners();
  forEachEdge([&](std::size_t i, std::size_t j) { meets = meets || segmentMeets(b, ca[i], ca[j]); });
  forEachEdge([&](std::size_t i, std::size_t j) { meets = meets || segmentMeets(a, cb[i], cb[j]); });
  return meets;
}

double gapOf(const PosedBox& a, const PosedBox& b) {
  return orientedGap(a.box, a.pose, b.box, b.pose);
}

/** Least distance between segments [p0, p1] and [q0, q1] (closest points clamped in turn). */
double segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                       const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r), c = d1.dot(r), b = d1.dot(d2);
  const double denominator = a * e - b * b;
  double s = denominator > 1e-14 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0 || t > 1.0) {
    t = std::clamp(t, 0.0, 1.0);
    s = std::clamp((b * t - c) / a, 0.0, 1.0);
  }
  return (p0 + s * d1 - q0 - t * d2).norm();
}

/** The exact distance of two separated boxes: their closest points are a corner of one on
 *  the other, or a point on an edge of each. */
double exactDistance(const PosedBox& a, const PosedBox& b) {
  double least = std::numeric_limits<double>::infinity();
  const auto ca = a.corners(), cb = b.corners();
  for (const Eigen::Vector3d& p : ca) least = std::min(least, b.distanceTo(p));
  for (const Eigen::Vector3d& p : cb) least = std::min(least, a.distanceTo(p));
  forEachEdge([&](std::size_t i, std::size_t j) {
    forEachEdge([&](std::size_t k, std::size_t l) {
      least = std::min(least, segmentDistance(ca[i], ca[j], cb[k], cb[l]));
    });
  });
  return least;
}

PosedBox cube(double half, const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation) {
  PosedBox box{{Eigen::Vector3d::Constant(-half), Eigen::Vector3d::Constant(half)},
               Eigen::Isometry3d::Identity()};
  box.pose.linear() = rotation;
  box.pose.translation() = centre;
  return box;
}

TEST(OrientedGapTest, FacesApartGiveTheirDistance) {
  const PosedBox a = cube(0.5, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  const PosedBox b = cube(0.5, Eigen::Vector3d(1.3, 0.2, -0.1), Eigen::Matrix3d::Identity());
  EXPECT_NEAR(gapOf(a, b), 0.3, 1e-12);
  EXPECT_NEAR(gapOf(b, a), 0.3, 1e-12);
}

TEST(OrientedGapTest, ACornerTowardAFaceGivesItsDistance) {
  // b turned 45 degrees about z: its edge reaches sqrt(2)/2 toward a's face at x = 0.5.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const PosedBox a = cube(0.5, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  const PosedBox b = cube(0.5, Eigen::Vector3d(2.0, 0.0, 0.0), turn);
  EXPECT_NEAR(gapOf(a, b), 2.0 - 0.5 - std::sqrt(0.5), 1e-12);
}

TEST(OrientedGapTest, CrossingEdgesAreKeptApartAlongTheirCrossProduct) {
  // a turned about x (its top edge runs along x at z = sqrt(2)/2), b about y (its lowest edge
  // along y at c - sqrt(2)/2): the edges cross, sqrt(2) less than c apart along z, a x b
  // (no face normal of either box sees that whole gap).
  const Eigen::Matrix3d about_x = Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d about_y = Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const double c = 1.6;
  const PosedBox a = cube(0.5, Eigen::Vector3d::Zero(), about_x);
  const PosedBox b = cube(0.5, Eigen::Vector3d(0.0, 0.0, c), about_y);
  EXPECT_NEAR(exactDistance(a, b), c - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(gapOf(a, b), c - std::sqrt(2.0), 1e-12);
}

TEST(OrientedGapTest, NeverExceedsTheDistanceAndSeesEverySeparation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(0.05, 0.6);
  int separated = 0, seen = 0, overlapping = 0;
  double worst_share = 1.0;
  for (int trial = 0; trial < 3000; ++trial) {
    PosedBox boxes[2];
    for (PosedBox& posed : boxes) {
      const Eigen::Vector3d half(size(rng), size(rng), size(rng)), offset(unit(rng), unit(rng), unit(rng));
      posed.box = {offset * 0.2 - half, offset * 0.2 + half};  // not centred on its frame
      posed.pose.linear() =
          Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized().toRotationMatrix();
      posed.pose.translation() = 1.2 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    }
    const double bound = gapOf(boxes[0], boxes[1]);
    EXPECT_GE(bound, 0.0);
    if (overlap(boxes[0], boxes[1])) {
      EXPECT_EQ(bound, 0.0) << "trial " << trial;
      ++overlapping;
      continue;
    }
    const double exact = exactDistance(boxes[0], boxes[1]);
    EXPECT_LE(bound, exact + 1e-12) << "trial " << trial;
    if (exact > 1e-3) {
      ++separated;
      if (bound > 0.0) ++seen;
      worst_share = std::min(worst_share, bound / exact);
    }
  }
  EXPECT_GT(separated, 300);
  EXPECT_GT(overlapping, 300);
  // The separating-axis theorem: two boxes apart are apart along one of the fifteen axes.
  EXPECT_EQ(seen, separated);
  EXPECT_GT(worst_share, 0.0);
}

TEST(OrientedGapTest, AnEmptyBoxBoundsNothing) {
  const PosedBox a = cube(0.5, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  const Aabb empty;
  EXPECT_EQ(orientedGap(empty, Eigen::Isometry3d::Identity(), a.box, a.pose), 0.0);
}

}  // namespace
}  // namespace varplan
