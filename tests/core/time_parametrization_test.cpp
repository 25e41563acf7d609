// The time parametrisation against known optimal times, and its samples against the limits
// by finite differences of the positions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "varplan/kit/trajectory/time_parametrization.h"

namespace varplan {
namespace {

JointMotionLimits limitsOf(std::vector<double> velocity, std::vector<double> acceleration) {
  return {Eigen::Map<Eigen::VectorXd>(velocity.data(), Eigen::Index(velocity.size())),
          Eigen::Map<Eigen::VectorXd>(acceleration.data(), Eigen::Index(acceleration.size()))};
}

Configuration point(std::initializer_list<double> values) {
  Configuration q(Eigen::Index(values.size()));
  Eigen::Index k = 0;
  for (double v : values) q[k++] = v;
  return q;
}

/** Rest to rest over distance L at most v and a: trapezoid, or triangle when L < v^2 / a. */
double restToRest(double length, double v, double a) {
  return length >= v * v / a ? length / v + v / a : 2.0 * std::sqrt(length / a);
}

double durationOf(const Path& path, double deviation, const JointMotionLimits& limits) {
  return timeOptimalProfile(BlendedPath(path, deviation), limits).duration();
}

TEST(TimeParametrization, OneSegmentTakesTheTrapezoidsTime) {
  const JointMotionLimits limits = limitsOf({1.0}, {2.0});
  EXPECT_NEAR(durationOf({point({0}), point({3})}, 0.1, limits), restToRest(3, 1, 2), 1e-3);      // 3.5 s
  EXPECT_NEAR(durationOf({point({0}), point({0.2})}, 0.1, limits), restToRest(0.2, 1, 2), 1e-3);  // triangle
}

TEST(TimeParametrization, TheSlowestJointSetsTheTimeOfAStraightMove) {
  // Joint 1 moves 2, joint 2 moves 1 at half joint 1's limits: both limits bind alike.
  const JointMotionLimits limits = limitsOf({1.0, 0.25}, {1.0, 0.25});
  const Path path{point({0, 0}), point({2, 1})};
  // Along the segment s = sqrt(5): joint 2's share 1/sqrt(5) gives ds/dt <= 0.25 sqrt(5).
  const double v = 0.25 * std::sqrt(5.0), a = 0.25 * std::sqrt(5.0);
  EXPECT_NEAR(durationOf(path, 0.1, limits), restToRest(std::sqrt(5.0), v, a), 1e-3);
  EXPECT_NEAR(restToRestDuration(path, limits), restToRest(std::sqrt(5.0), v, a), 1e-12);
}

TEST(TimeParametrization, AReversalRestsAtTheCorner) {
  const JointMotionLimits limits = limitsOf({1.0, 1.0}, {1.0, 1.0});
  const Path there_and_back{point({0, 0}), point({2, 0}), point({0, 0})};
  EXPECT_NEAR(durationOf(there_and_back, 0.1, limits), 2 * restToRest(2, 1, 1), 2e-3);
  const TimeProfile profile = timeOptimalProfile(BlendedPath(there_and_back, 0.1), limits);
  ASSERT_EQ(profile.stop_times.size(), 1u);
  EXPECT_NEAR(profile.stop_times[0], restToRest(2, 1, 1), 1e-3);
}

TEST(TimeParametrization, ABlendStaysWithinItsDeviationAndKeepsTheTangent) {
  const Path corner{point({0, 0}), point({1, 0}), point({1, 1})};
  const BlendedPath path(corner, 0.05);
  ASSERT_EQ(path.pieces().size(), 3u);
  const PathPiece& arc = path.pieces()[1];
  ASSERT_TRUE(arc.arc);
  // Kunz and Stilman: the arc's midpoint is max_deviation from the corner (here the reach
  // 0.05 sin 45 / (1 - cos 45) is below half a segment, so the deviation bounds the blend).
  const PathPoint middle = path.at(1, arc.start + arc.length / 2);
  EXPECT_NEAR((middle.q - corner[1]).norm(), 0.05, 1e-12);
  for (std::size_t k = 0; k + 1 < path.pieces().size(); ++k) {  // C1 where pieces meet
    const PathPiece& next = path.pieces()[k + 1];
    const PathPoint end = path.at(k, next.start), begin = path.at(k + 1, next.start);
    EXPECT_LT((end.q - begin.q).norm(), 1e-12);
    EXPECT_LT((end.dq - begin.dq).norm(), 1e-12);
  }
  EXPECT_LT(path.length(), 2.0);  // the blend cuts the corner
}

TEST(TimeParametrization, BlendingIsFasterThanRestingAtEveryCorner) {
  const JointMotionLimits limits = limitsOf({1.0, 1.0}, {2.0, 2.0});
  Path zigzag;
  for (int k = 0; k < 10; ++k) zigzag.push_back(point({0.3 * k, (k % 2) * 0.1}));
  const double blended = durationOf(zigzag, 0.05, limits), resting = durationOf(zigzag, 0.0, limits);
  EXPECT_NEAR(resting, restToRestDuration(zigzag, limits), 1e-3 * resting);
  EXPECT_LT(blended, 0.8 * resting);
}

TEST(TimeParametrization, ANearlyStraightCornerIsPassedExactlyWithoutAStop) {
  const Path corner{point({0, 0}), point({1, 0}), point({2, 1e-6})};  // a turn of 1e-6 rad
  const BlendedPath path(corner, 0.05);
  ASSERT_EQ(path.pieces().size(), 2u);
  EXPECT_FALSE(path.pieces()[1].arc);
  EXPECT_FALSE(path.pieces()[1].stop_at_start);
  EXPECT_EQ(path.at(1, path.pieces()[1].start).q, corner[1]);  // through the corner itself
  const JointMotionLimits limits = limitsOf({1.0, 1.0}, {2.0, 2.0});
  const double duration = timeOptimalProfile(path, limits).duration();
  EXPECT_NEAR(duration, restToRest(path.length(), 1, 2), 1e-3);  // as fast as one straight segment
}

/** A seeded random polyline of `points` points in `dof` joints. */
Path randomPolyline(int dof, int points, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> step(-0.3, 0.3);
  Path path{Configuration::Zero(dof)};
  for (int k = 1; k < points; ++k) {
    Configuration q = path.back();
    for (int j = 0; j < dof; ++j) q[j] += step(rng);
    path.push_back(q);
  }
  return path;
}

TEST(TimeParametrization, SamplesKeepEveryLimitByFiniteDifferences) {
  const JointMotionLimits limits = limitsOf({1.0, 0.5, 2.0}, {2.0, 1.0, 4.0});
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Path polyline = randomPolyline(3, 12, seed);
    const BlendedPath path(polyline, 0.05);
    const Trajectory t = sampleTrajectory(path, timeOptimalProfile(path, limits), 0.01);
    ASSERT_GE(t.times.size(), 3u);
    EXPECT_EQ(t.times.front(), 0.0);
    EXPECT_EQ(t.positions.front(), polyline.front());
    EXPECT_LT((t.positions.back() - polyline.back()).norm(), 1e-12);
    EXPECT_TRUE(t.velocities.front().isZero() && t.velocities.back().isZero());
    for (std::size_t k = 0; k < t.times.size(); ++k) {
      EXPECT_LE((t.velocities[k].array().abs() / limits.max_velocity.array()).maxCoeff(), 1.0 + 1e-9);
      EXPECT_LE((t.accelerations[k].array().abs() / limits.max_acceleration.array()).maxCoeff(), 1.0 + 1e-9);
      if (k == 0) continue;
      ASSERT_GT(t.times[k], t.times[k - 1]);
      const Eigen::ArrayXd fd_velocity =
          (t.positions[k] - t.positions[k - 1]).array() / (t.times[k] - t.times[k - 1]);
      EXPECT_LE((fd_velocity.abs() / limits.max_velocity.array()).maxCoeff(), 1.0 + 1e-9) << "seed " << seed;
      if (k + 1 == t.times.size()) continue;
      const Eigen::ArrayXd next =
          (t.positions[k + 1] - t.positions[k]).array() / (t.times[k + 1] - t.times[k]);
      const Eigen::ArrayXd fd_acceleration = (next - fd_velocity) / ((t.times[k + 1] - t.times[k - 1]) / 2);
      // A second difference averages the acceleration over two periods: within the limits.
      EXPECT_LE((fd_acceleration.abs() / limits.max_acceleration.array()).maxCoeff(), 1.0 + 1e-6)
          << "seed " << seed;
    }
    EXPECT_LT(t.duration(), restToRestDuration(polyline, limits));
  }
}

TEST(TimeParametrization, SamplesLieOnTheBlendedPathWithinTheDeviation) {
  const Path polyline = randomPolyline(4, 8, 7);
  const BlendedPath path(polyline, 0.02);
  const JointMotionLimits limits = limitsOf({1, 1, 1, 1}, {1, 1, 1, 1});
  const Trajectory t = sampleTrajectory(path, timeOptimalProfile(path, limits), 0.005);
  for (const Configuration& q : t.positions) {
    double nearest = INFINITY;  // the distance to the polyline
    for (std::size_t k = 1; k < polyline.size(); ++k) {
      const Eigen::VectorXd d = polyline[k] - polyline[k - 1];
      const double u = std::clamp((q - polyline[k - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (polyline[k - 1] + u * d - q).norm());
    }
    EXPECT_LE(nearest, 0.02 + 1e-12);
  }
}

}  // namespace
}  // namespace varplan
