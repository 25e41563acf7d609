#include "varplan/plugin/path_utils.h"

#include <gtest/gtest.h>

namespace varplan {
namespace {

Path threePoint() {
  return {Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 4), Eigen::Vector2d(3, 5)};
}

TEST(PathUtils, LengthIsSumOfSegmentNorms) {
  EXPECT_DOUBLE_EQ(pathLength(threePoint()), 6.0);
}

TEST(PathUtils, UniformParameters) {
  const Eigen::VectorXd u = uniformParameters(5);
  EXPECT_DOUBLE_EQ(u[0], 0.0);
  EXPECT_DOUBLE_EQ(u[2], 0.5);
  EXPECT_DOUBLE_EQ(u[4], 1.0);
}

TEST(PathUtils, UpsamplingKeepsEveryVertexAndTheLength) {
  const Path path = threePoint();
  const Path dense = resamplePath(path, 12);
  ASSERT_EQ(dense.size(), 12u);
  EXPECT_NEAR(pathLength(dense), pathLength(path), 1e-12);
  for (const Configuration& vertex : path) {
    bool found = false;
    for (const Configuration& q : dense) found = found || (q - vertex).norm() < 1e-15;
    EXPECT_TRUE(found);
  }
  EXPECT_EQ(dense.front(), path.front());
  EXPECT_EQ(dense.back(), path.back());
}

TEST(PathUtils, DownsamplingKeepsTheEnds) {
  const Path sparse = resamplePath(resamplePath(threePoint(), 50), 4);
  ASSERT_EQ(sparse.size(), 4u);
  EXPECT_EQ(sparse.front(), threePoint().front());
  EXPECT_EQ(sparse.back(), threePoint().back());
}

TEST(PathUtils, DensifyBoundsEveryJointStep) {
  const Path dense = densifyPath(threePoint(), 0.25);
  for (std::size_t k = 1; k < dense.size(); ++k) {
    EXPECT_LE((dense[k] - dense[k - 1]).cwiseAbs().maxCoeff(), 0.25 + 1e-12);
  }
  EXPECT_EQ(dense.back(), threePoint().back());
}

TEST(PathUtils, StraightPathIsEvenlySpaced) {
  const Path line = straightPath(Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2), 5);
  ASSERT_EQ(line.size(), 5u);
  EXPECT_NEAR((line[1] - Eigen::Vector2d(0.5, 0.5)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace varplan
