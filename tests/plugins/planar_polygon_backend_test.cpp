// The planar_polygon backend through real chains: hand-computed distances (link to
// polygon, concave notch, bounds, self-collision) and the analytic gradient.
#include "planar_polygon_backend.h"

#include <gtest/gtest.h>

#include <random>

#include "support/finite_difference.h"
#include "support/planar_fixtures.h"

namespace varplan::test {
namespace {

using planar_polygon::PlanarPolygonBackend;

constexpr double kExact = 1e-9;

TEST(PlanarPolygonBackend, LinkToSquare) {
  auto chain = makeChain({10});
  World world;
  world.obstacles.push_back(square(12, -1, 2));
  PlanarPolygonBackend backend(*chain, world, {});
  const DistanceResult d = backend.distance(Eigen::VectorXd::Zero(1));
  EXPECT_NEAR(d.distance, 2.0, kExact);
  EXPECT_EQ(d.body_a.kind, BodyRef::Kind::RobotLink);
  EXPECT_EQ(d.body_b.kind, BodyRef::Kind::Obstacle);
}

TEST(PlanarPolygonBackend, PaddingShrinksTheDistance) {
  auto chain = makeChain({10});
  World world;
  world.obstacles.push_back(square(12, -1, 2));
  PlanarPolygonBackend backend(*chain, world, CollisionOptions{0.5});
  EXPECT_NEAR(backend.distance(Eigen::VectorXd::Zero(1)).distance, 1.5, kExact);
}

TEST(PlanarPolygonBackend, ConcaveNotchIsNotItsHull) {
  // A U-shaped obstacle; a unit link (a 1 x 1 square) sits in the notch, 0.5 from both walls.
  planar_chain::ChainSpec spec;
  spec.base = {2.5, 3.5};
  spec.link_lengths = {1.0};
  spec.link_width = 1.0;
  planar_chain::PlanarChainModel chain(spec);
  World world;
  world.obstacles.push_back(polygonBody({{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}}));
  PlanarPolygonBackend backend(chain, world, {});
  EXPECT_NEAR(backend.distance(Eigen::VectorXd::Zero(1)).distance, 0.5, kExact);
  // Turned down by 90 degrees it spans x in [2, 3]: it touches the notch's left wall.
  EXPECT_NEAR(backend.distance(Eigen::VectorXd::Constant(1, deg(-90))).distance, 0.0, kExact);
}

TEST(PlanarPolygonBackend, PenetrationIsNegative) {
  auto chain = makeChain({10});
  World world;
  world.obstacles.push_back(square(9, -3, 4));  // overlaps the link's last unit along x
  PlanarPolygonBackend backend(*chain, world, {});
  EXPECT_NEAR(backend.distance(Eigen::VectorXd::Zero(1)).distance, -1.0, kExact);
  EXPECT_TRUE(backend.inCollision(Eigen::VectorXd::Zero(1)));
}

TEST(PlanarPolygonBackend, PenetrationIsTheDeepestOfAnyPair) {
  // The link (x in [0, 10], y in [-1, 1]) overlaps the first square by 0.5 and the second by 1.
  // The first one's overlap is no reason to skip the second, whose box gap (0) is not a lower
  // bound of a penetration: the least signed distance is the deeper overlap.
  auto chain = makeChain({10});
  World world;
  world.obstacles.push_back(square(2, 0.5, 3, "shallow"));  // y in [0.5, 3.5]
  world.obstacles.push_back(square(6, -1.5, 1.5, "deep"));  // y in [-1.5, 0]
  PlanarPolygonBackend backend(*chain, world, {});
  const DistanceResult d = backend.distance(Eigen::VectorXd::Zero(1));
  EXPECT_NEAR(d.distance, -1.0, kExact);
  EXPECT_EQ(d.body_b.index, 1);
}

TEST(PlanarPolygonBackend, Bounds) {
  auto chain = makeChain({10});
  World world;
  world.bounds = PlanarBounds{{-5, -5}, {12, 5}};
  PlanarPolygonBackend backend(*chain, world, {});
  const DistanceResult d = backend.distance(Eigen::VectorXd::Zero(1));
  EXPECT_NEAR(d.distance, 2.0, kExact);
  EXPECT_EQ(d.body_b.kind, BodyRef::Kind::Bounds);
  // Pointing straight up the tip (width 2) reaches y = 10 > 5: 5 outside.
  EXPECT_NEAR(backend.distance(Eigen::VectorXd::Constant(1, deg(90))).distance, -5.0, kExact);
}

TEST(PlanarPolygonBackend, SelfCollisionOfNonAdjacentLinks) {
  // Links 10, 4, 10 folded into a U: link 3 runs back over link 1, 2 units above it.
  auto chain = makeChain({10, 4, 10});
  PlanarPolygonBackend backend(*chain, World{}, {});
  const Eigen::Vector3d q(0, deg(90), deg(90));
  const DistanceResult d = backend.distance(q);
  EXPECT_NEAR(d.distance, 2.0, kExact);
  EXPECT_EQ(d.body_a.index, 0);
  EXPECT_EQ(d.body_b.index, 2);
  // Middle link shortened to 2: the outer links touch.
  auto short_chain = makeChain({10, 2, 10});
  PlanarPolygonBackend short_backend(*short_chain, World{}, {});
  EXPECT_NEAR(short_backend.distance(q).distance, 0.0, kExact);
}

TEST(PlanarPolygonBackend, RejectsSpatialShapes) {
  auto chain = makeChain({10});
  World world;
  world.obstacles.push_back(Body{"ball", Sphere{1.0}, Eigen::Isometry3d::Identity()});
  EXPECT_THROW(PlanarPolygonBackend(*chain, world, {}), std::exception);
}

/** Central differences agree with the analytic gradient wherever the closest pair
 *  does not switch within the stencil (there d(q) is smooth). */
TEST(PlanarPolygonBackend, GradientMatchesFiniteDifferences) {
  auto chain = makeChain({10, 9, 8, 7, 6, 5});
  World world;
  world.obstacles.push_back(square(20, 5, 6));
  world.obstacles.push_back(polygonBody({{-15, 12}, {-9, 14}, {-12, 20}}));
  world.obstacles.push_back(polygonBody({{5, -30}, {15, -30}, {15, -20}, {10, -25}, {5, -20}}));  // concave
  world.bounds = PlanarBounds{{-50, -50}, {50, 50}};
  PlanarPolygonBackend backend(*chain, world, {});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  constexpr double kStep = 1e-6;
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 100; ++trial) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) q[j] = angle(rng);
    const DistanceResult d = backend.distance(q, true);
    const auto same = [&d](const DistanceResult& e) {
      return e.body_a.index == d.body_a.index && e.body_b.index == d.body_b.index &&
             e.body_b.kind == d.body_b.kind && (e.distance > 0) == (d.distance > 0);
    };
    bool smooth = true;  // the closest pair holds across the stencil
    for (int j = 0; j < 6 && smooth; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += kStep;
      qm[j] -= kStep;
      smooth = same(backend.distance(qp)) && same(backend.distance(qm));
    }
    if (!smooth) continue;
    const Eigen::VectorXd numeric = centralGradient(
        [&backend](const Eigen::VectorXd& x) { return backend.distance(x).distance; }, q, kStep);
    ++checked;
    // Tolerance: central differences err by O(h^2 d''') plus rounding O(eps/h) ~ 1e-10 here;
    // 1e-5 relative leaves room for kinks of vertex-edge switches inside the stencil.
    EXPECT_LT((numeric - d.gradient).norm(), 1e-5 * std::max(1.0, d.gradient.norm()))
        << "q = " << q.transpose();
  }
  EXPECT_GE(checked, 50);
}

}  // namespace
}  // namespace varplan::test
