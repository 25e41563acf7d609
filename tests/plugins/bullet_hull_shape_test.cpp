// The bullet backend's hull shape: its scan finds the support vertex Bullet's own scan finds,
// index for index (the first of equal dot products), on a Panda mesh's vertices, on every
// remainder of the scan's four lanes and on ties; its climb along the hull's edges reaches the
// same largest dot product on every Panda link mesh; GJK's non-virtual dispatch reaches it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "hull_shape.h"
#include "mesh_loader.h"

namespace varplan::test {
namespace {

using bullet_backend::HullShape;
const std::filesystem::path kRobots = std::filesystem::path(VARPLAN_SOURCE_DIR) / "robots";

int bulletIndex(const std::vector<btVector3>& points, const btVector3& direction) {
  btScalar unused;
  return int(direction.maxDot(points.data(), long(points.size()), unused));
}

btVector3 randomDirection(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return btVector3(normal(rng), normal(rng), normal(rng));
}

std::vector<btVector3> meshPoints(const std::string& name) {
  const auto mesh = mesh::loadMesh(kRobots / "panda/meshes/collision" / name, Eigen::Vector3d::Ones());
  std::vector<btVector3> points;
  for (const Eigen::Vector3d& v : mesh->vertices) points.emplace_back(v.x(), v.y(), v.z());
  return points;
}

TEST(HullShape, FindsBulletsSupportIndexOnAPandaMesh) {
  const std::vector<btVector3> points = meshPoints("link3.obj");
  ASSERT_GT(points.size(), 100u);
  const HullShape shape(points);
  std::mt19937 rng(3);
  for (int k = 0; k < 10000; ++k) {
    const btVector3 d = randomDirection(rng);
    ASSERT_EQ(shape.supportIndex(d), bulletIndex(points, d)) << "direction " << k;
  }
}

TEST(HullShape, ClimbReachesTheLargestDotProductOnEveryPandaLink) {
  std::mt19937 rng(11);
  for (const std::string name : {"link0.obj", "link1.obj", "link2.obj", "link3.obj", "link4.obj", "link5.obj",
                                 "link6.obj", "link7.obj", "hand.obj", "finger.obj"}) {
    const std::vector<btVector3> points = meshPoints(name);
    const HullShape shape(points);
    ASSERT_TRUE(shape.climbs()) << name << ": " << points.size() << " points";
    constexpr int kDirections = 100000;
    double worst = 0.0;
    long reads = 0;
    for (int k = 0; k < kDirections; ++k) {
      const btVector3 d = randomDirection(rng).normalized();
      const double shortfall =
          points[std::size_t(shape.supportIndex(d))].dot(d) - points[std::size_t(shape.climbIndex(d))].dot(d);
      worst = std::max(worst, shortfall);
      reads += shape.climbReads(d);
    }
    EXPECT_LE(worst, 1e-7) << name;
    std::cout << name << ": " << points.size() << " points, the climb reads " << double(reads) / kDirections
              << " a direction, stops at most " << worst << " m short\n";
  }
}

TEST(HullShape, TakesTheFirstOfEqualDotProductsForEveryCount) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> corner(0, 7);
  for (int n = 1; n <= 13; ++n) {
    std::vector<btVector3> points;  // cube corners, repeated: most directions below tie
    for (int i = 0; i < n; ++i) {
      const int c = corner(rng);
      points.emplace_back(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
    }
    const HullShape shape(points);
    for (const btVector3& d : {btVector3(1, 0, 0), btVector3(0, -1, 0), btVector3(0, 0, 1),
                               btVector3(1, 1, 0), btVector3(0, 0, 0), randomDirection(rng)}) {
      EXPECT_EQ(shape.supportIndex(d), bulletIndex(points, d)) << n << " points";
    }
  }
}

TEST(HullShape, GjksNonVirtualSupportReachesTheScan) {
  const std::vector<btVector3> points{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {0.2, 0.2, 0.2}};
  const HullShape shape(points);
  btConvexHullShape plain;
  for (const btVector3& p : points) plain.addPoint(p, false);
  plain.recalcLocalAabb();
  EXPECT_EQ(shape.getShapeType(), CUSTOM_CONVEX_SHAPE_TYPE);
  std::mt19937 rng(9);
  for (int k = 0; k < 100; ++k) {
    const btVector3 d = randomDirection(rng);
    EXPECT_EQ(shape.localGetSupportVertexWithoutMarginNonVirtual(d),
              plain.localGetSupportVertexWithoutMarginNonVirtual(d));
  }
  const std::vector<btVector3> link = meshPoints("link4.obj");  // enough vertices to climb
  const HullShape climbing(link);
  btConvexHullShape plain_link;
  for (const btVector3& p : link) plain_link.addPoint(p, false);
  for (int k = 0; k < 100; ++k) {
    const btVector3 d = randomDirection(rng);
    EXPECT_NEAR(climbing.localGetSupportVertexWithoutMarginNonVirtual(d).dot(d),
                plain_link.localGetSupportVertexWithoutMarginNonVirtual(d).dot(d), 1e-7 * d.length());
    EXPECT_EQ(climbing.scannedSupport(d), plain_link.localGetSupportVertexWithoutMarginNonVirtual(d));
  }
  btVector3 lo, hi, plain_lo, plain_hi;
  shape.getAabb(btTransform::getIdentity(), lo, hi);
  plain.getAabb(btTransform::getIdentity(), plain_lo, plain_hi);
  EXPECT_EQ(lo, plain_lo);
  EXPECT_EQ(hi, plain_hi);
}

}  // namespace
}  // namespace varplan::test
