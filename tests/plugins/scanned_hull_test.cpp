// The bullet backend's hull shape finds the support vertex Bullet's own scan finds, index for
// index (the first of equal dot products), on a Panda mesh's vertices, on every remainder of
// the scan's four lanes and on ties; and GJK's non-virtual dispatch reaches it.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "mesh_loader.h"
#include "scanned_hull_shape.h"

namespace varplan::test {
namespace {

using bullet_backend::ScannedHullShape;
const std::filesystem::path kRobots = std::filesystem::path(VARPLAN_SOURCE_DIR) / "robots";

int bulletIndex(const std::vector<btVector3>& points, const btVector3& direction) {
  btScalar unused;
  return int(direction.maxDot(points.data(), long(points.size()), unused));
}

btVector3 randomDirection(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return btVector3(normal(rng), normal(rng), normal(rng));
}

TEST(ScannedHullShape, FindsBulletsSupportIndexOnAPandaMesh) {
  const auto mesh = mesh::loadMesh(kRobots / "panda/meshes/collision/link3.obj", Eigen::Vector3d::Ones());
  std::vector<btVector3> points;
  for (const Eigen::Vector3d& v : mesh->vertices) points.emplace_back(v.x(), v.y(), v.z());
  ASSERT_GT(points.size(), 100u);
  const ScannedHullShape shape(points);
  std::mt19937 rng(3);
  for (int k = 0; k < 10000; ++k) {
    const btVector3 d = randomDirection(rng);
    ASSERT_EQ(shape.supportIndex(d), bulletIndex(points, d)) << "direction " << k;
  }
}

TEST(ScannedHullShape, TakesTheFirstOfEqualDotProductsForEveryCount) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> corner(0, 7);
  for (int n = 1; n <= 13; ++n) {
    std::vector<btVector3> points;  // cube corners, repeated: most directions below tie
    for (int i = 0; i < n; ++i) {
      const int c = corner(rng);
      points.emplace_back(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
    }
    const ScannedHullShape shape(points);
    for (const btVector3& d : {btVector3(1, 0, 0), btVector3(0, -1, 0), btVector3(0, 0, 1),
                               btVector3(1, 1, 0), btVector3(0, 0, 0), randomDirection(rng)}) {
      EXPECT_EQ(shape.supportIndex(d), bulletIndex(points, d)) << n << " points";
    }
  }
}

TEST(ScannedHullShape, GjksNonVirtualSupportReachesTheScan) {
  const std::vector<btVector3> points{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {0.2, 0.2, 0.2}};
  const ScannedHullShape shape(points);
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
  btVector3 lo, hi, plain_lo, plain_hi;
  shape.getAabb(btTransform::getIdentity(), lo, hi);
  plain.getAabb(btTransform::getIdentity(), plain_lo, plain_hi);
  EXPECT_EQ(lo, plain_lo);
  EXPECT_EQ(hi, plain_hi);
}

}  // namespace
}  // namespace varplan::test
