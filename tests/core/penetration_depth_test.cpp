// Core's GJK + EPA penetration depth against known answers: two rotated boxes against the
// separating-axis test over their 15 axes (the exact depth of two boxes), a sphere inside a
// box and two spheres against hand-computed depths, capsules whose axes are apart, solids
// that do not meet; the witnesses always lie a depth apart along the normal. convexSeparation
// against the hand-computed distance of a ball to a rotated box (its centre to the nearest
// point of the box, less the radius), with witnesses on both surfaces; nothing where they meet.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "varplan/kit/spatial/penetration_depth.h"

namespace varplan {
namespace {

struct Box {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Ones();

  ConvexSolid solid() const {
    return {[*this](const Eigen::Vector3d& d) {
              const Eigen::Vector3d local = pose.linear().transpose() * d;
              return Eigen::Vector3d(pose * half.cwiseProduct(local.cwiseSign()));
            },
            0.0};
  }
  bool holds(const Eigen::Vector3d& point, double slack) const {
    return ((pose.inverse() * point).cwiseAbs() - half).maxCoeff() <= slack;
  }
};

/** The exact penetration depth of two boxes: the least overlap of their projections over the
 *  15 separating-axis candidates (face normals and edge cross products); <= 0 when apart. */
double separatingAxisDepth(const Box& a, const Box& b) {
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(a.pose.linear().col(i));
  for (int i = 0; i < 3; ++i) axes.push_back(b.pose.linear().col(i));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = a.pose.linear().col(i).cross(b.pose.linear().col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  auto radius = [](const Box& box, const Eigen::Vector3d& axis) {
    return (box.pose.linear().transpose() * axis).cwiseAbs().dot(box.half);
  };
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& axis : axes) {
    const double centres = std::abs(axis.dot(b.pose.translation() - a.pose.translation()));
    least = std::min(least, radius(a, axis) + radius(b, axis) - centres);
  }
  return least;
}

Eigen::Isometry3d randomPose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  pose.translation() = spread * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return pose;
}

void expectWitnessesADepthApart(const Penetration& p) {
  EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
  EXPECT_LT((p.point_b - p.point_a - p.depth * p.normal).norm(), 1e-9);
}

TEST(PenetrationDepth, OfRotatedBoxesIsTheSeparatingAxisDepth) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> size(0.05, 0.6);
  int overlapping = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Box a{randomPose(rng, 0.0), {size(rng), size(rng), size(rng)}};
    Box b{randomPose(rng, 0.8), {size(rng), size(rng), size(rng)}};
    const double exact = separatingAxisDepth(a, b);
    const std::optional<Penetration> p = penetration(a.solid(), b.solid());
    if (exact < -1e-9) {
      EXPECT_FALSE(p) << "trial " << trial << ": apart by " << -exact;
      continue;
    }
    if (exact < 1e-9) continue;  // touching: either answer
    ++overlapping;
    ASSERT_TRUE(p) << "trial " << trial;
    EXPECT_NEAR(p->depth, exact, 1e-9) << "trial " << trial;
    expectWitnessesADepthApart(*p);
    EXPECT_TRUE(a.holds(p->point_a, 1e-9) && b.holds(p->point_b, 1e-9)) << "trial " << trial;
  }
  EXPECT_GT(overlapping, 500);
}

TEST(PenetrationDepth, OfASphereInsideABoxIsItsRadiusPlusItsCentresDepth) {
  const Box box{Eigen::Isometry3d::Identity(), {0.05, 0.1, 0.025}};
  const Eigen::Vector3d centre(0.01, 0.0, 0.005);
  const ConvexSolid sphere{[centre](const Eigen::Vector3d&) { return centre; }, 0.07};
  const std::optional<Penetration> p = penetration(sphere, box.solid());
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->depth, 0.07 + (0.025 - 0.005), 1e-12);
  EXPECT_NEAR(p->normal.z(), 1.0, 1e-12);  // out through the top face, the nearest
  EXPECT_NEAR(p->point_b.z(), 0.025, 1e-12);
  expectWitnessesADepthApart(*p);
}

TEST(PenetrationDepth, OfTwoSpheresIsTheirRadiiLessTheirCentresDistance) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d ca(u(rng), u(rng), u(rng)), cb(u(rng), u(rng), u(rng));
    const ConvexSolid a{[ca](const Eigen::Vector3d&) { return ca; }, 0.07};
    const ConvexSolid b{[cb](const Eigen::Vector3d&) { return cb; }, 0.05};
    const double exact = 0.12 - (ca - cb).norm();
    const std::optional<Penetration> p = penetration(a, b);
    if (exact <= 0.0) {
      EXPECT_FALSE(p);
      continue;
    }
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->depth, exact, 1e-12);
    EXPECT_LT((p->normal - (ca - cb).normalized()).norm(), 1e-9);
    expectWitnessesADepthApart(*p);
  }
}

/** A capsule through `centre` with half axis `axis`: a segment core and a radius. */
ConvexSolid capsule(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius) {
  return {[centre, axis](const Eigen::Vector3d& d) {
            return Eigen::Vector3d(centre + (d.dot(axis) >= 0.0 ? axis : -axis));
          },
          radius};
}

TEST(PenetrationDepth, OfCrossedCapsulesIsTheirRadiiLessTheirAxesDistance) {
  // Axes along x at z = 0 and along y at z = 0.03: 0.03 apart; radii 0.02 + 0.025.
  const auto a = capsule({0, 0, 0}, {0.2, 0, 0}, 0.02), b = capsule({0.05, 0, 0.03}, {0, 0.2, 0}, 0.025);
  const std::optional<Penetration> p = penetration(a, b);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->depth, 0.045 - 0.03, 1e-12);
  EXPECT_NEAR(p->normal.z(), -1.0, 1e-12);
  EXPECT_NEAR(p->point_a.x(), 0.05, 1e-12);  // below b's axis, on a's top
  EXPECT_NEAR(p->point_a.z(), 0.02, 1e-12);
  expectWitnessesADepthApart(*p);
  // Axes crossing: the cores meet in a flat difference, out of it along z by the radii.
  const auto c = capsule({0.05, 0, 0}, {0, 0.2, 0}, 0.025);
  const std::optional<Penetration> q = penetration(a, c);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->depth, 0.045, 1e-12);
  EXPECT_NEAR(std::abs(q->normal.z()), 1.0, 1e-12);
  expectWitnessesADepthApart(*q);
}

TEST(PenetrationDepth, IsNothingForSolidsApartAndTheSameBitsEveryTime) {
  const Box a{Eigen::Isometry3d::Identity(), {0.1, 0.1, 0.1}};
  Box b = a;
  b.pose.translation() = Eigen::Vector3d(0.25, 0.01, 0.0);
  EXPECT_FALSE(penetration(a.solid(), b.solid()));
  std::mt19937 rng(5);
  Box c{randomPose(rng, 0.1), {0.1, 0.2, 0.05}};
  const std::optional<Penetration> first = penetration(a.solid(), c.solid());
  ASSERT_TRUE(first);
  for (int repeat = 0; repeat < 10; ++repeat) {
    const std::vector<double> churn(std::size_t(1 + repeat * 37));  // moves the heap about
    const std::optional<Penetration> again = penetration(a.solid(), c.solid());
    ASSERT_TRUE(again);
    EXPECT_EQ(again->depth, first->depth);
    EXPECT_EQ(again->point_a, first->point_a);
    EXPECT_FALSE(churn.empty());
  }
}

TEST(ConvexSeparation, OfABallAndARotatedBoxIsItsCentresDistanceLessTheRadius) {
  std::mt19937 rng(13);
  int apart = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Box box{randomPose(rng, 0.2), {0.1, 0.05, 0.2}};
    const Eigen::Vector3d centre = randomPose(rng, 0.5).translation();
    const double radius = 0.03;
    const ConvexSolid ball{[centre](const Eigen::Vector3d&) { return centre; }, radius};
    const Eigen::Vector3d local = box.pose.inverse() * centre;
    const Eigen::Vector3d nearest = box.pose * local.cwiseMax(-box.half).cwiseMin(box.half);
    const double exact = (centre - nearest).norm() - radius;
    const std::optional<Separation> s = convexSeparation(ball, box.solid());
    if (exact <= 1e-9) {
      EXPECT_FALSE(s) << trial;
      continue;
    }
    ++apart;
    ASSERT_TRUE(s) << trial;
    EXPECT_NEAR(s->distance, exact, 1e-9) << trial;
    EXPECT_LT((s->point_b - nearest).norm(), 1e-6) << trial;  // on the box, nearest the ball
    EXPECT_NEAR((s->point_a - centre).norm(), radius, 1e-9) << trial;
    EXPECT_NEAR((s->point_a - s->point_b).norm(), s->distance, 1e-9) << trial;
    EXPECT_NEAR(s->normal.norm(), 1.0, 1e-12);
    EXPECT_GT(s->normal.dot(centre - nearest), 0.0);  // from the box to the ball
  }
  EXPECT_GT(apart, 100);
}

}  // namespace
}  // namespace varplan
