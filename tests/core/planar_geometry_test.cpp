#include "varplan/kit/planar/planar_geometry.h"

#include <gtest/gtest.h>

namespace varplan::planar {
namespace {

double totalArea(const std::vector<std::vector<Point>>& pieces) {
  double area = 0.0;
  for (const auto& piece : pieces) area += signedArea(piece);
  return area;
}

const std::vector<Point> kUShape{{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}};

TEST(PlanarGeometry, SignedAreaOfSquare) {
  EXPECT_DOUBLE_EQ(signedArea({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), 4.0);
  EXPECT_DOUBLE_EQ(signedArea({{0, 0}, {0, 2}, {2, 2}, {2, 0}}), -4.0);
}

TEST(PlanarGeometry, ConvexDecompositionCoversAConcavePolygon) {
  const auto pieces = convexDecomposition(kUShape);
  EXPECT_GE(pieces.size(), 3u);
  EXPECT_NEAR(totalArea(pieces), signedArea(kUShape), 1e-12);  // 36 - 8 = 28
  for (const auto& piece : pieces) EXPECT_TRUE(isConvex(piece));
}

TEST(PlanarGeometry, ClockwiseInputIsHandled) {
  std::vector<Point> reversed(kUShape.rbegin(), kUShape.rend());
  EXPECT_NEAR(totalArea(convexDecomposition(reversed)), 28.0, 1e-12);
}

TEST(PlanarGeometry, DefectsAreNamed) {
  EXPECT_FALSE(simplePolygonDefect(kUShape).has_value());
  EXPECT_NE(simplePolygonDefect({{0, 0}, {1, 1}})->find("at least 3"), std::string::npos);
  EXPECT_NE(simplePolygonDefect({{0, 0}, {1, 1}, {2, 2}})->find("zero area"), std::string::npos);
  EXPECT_NE(simplePolygonDefect({{0, 0}, {2, 2}, {2, 0}, {0, 2}})->find("not simple"),
            std::string::npos);  // bow tie
  EXPECT_NE(simplePolygonDefect({{0, 0}, {1, 0}, {1, 0}, {0, 1}})->find("coincide"), std::string::npos);
}

}  // namespace
}  // namespace varplan::planar
