// Hand-computed distances between convex polygons and to the workspace bounds.
#include "convex_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace varplan::planar_polygon {
namespace {

std::vector<Point> box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

constexpr double kExact = 1e-12;  // these cases are exact in floating point up to rounding

TEST(ConvexDistance, SeparatedEdgeToEdge) {
  const ConvexDistance d = convexDistance(box(0, 0, 2, 1), box(3, 0, 5, 1));
  EXPECT_NEAR(d.distance, 1.0, kExact);
  EXPECT_NEAR(d.normal.x(), -1.0, kExact);  // moving A left moves it away from B
  EXPECT_NEAR((d.point_a - d.point_b).norm(), 1.0, kExact);
}

TEST(ConvexDistance, SeparatedCornerToCorner) {
  const ConvexDistance d = convexDistance(box(0, -1, 10, 1), box(13, 4, 15, 6));
  EXPECT_NEAR(d.distance, std::sqrt(18.0), kExact);
  EXPECT_NEAR(d.point_a.x(), 10.0, kExact);
  EXPECT_NEAR(d.point_a.y(), 1.0, kExact);
  EXPECT_NEAR(d.point_b.x(), 13.0, kExact);
  EXPECT_NEAR(d.point_b.y(), 4.0, kExact);
}

TEST(ConvexDistance, VertexToEdgeOfRotatedSquare) {
  // A diamond whose left vertex is at (3, 0.5), one unit right of the box's right edge.
  const std::vector<Point> diamond{{4, -0.5}, {5, 0.5}, {4, 1.5}, {3, 0.5}};
  const ConvexDistance d = convexDistance(box(0, 0, 2, 1), diamond);
  EXPECT_NEAR(d.distance, 1.0, kExact);
  EXPECT_NEAR(d.point_b.x(), 3.0, kExact);
}

TEST(ConvexDistance, TouchingIsZero) {
  EXPECT_NEAR(convexDistance(box(0, 0, 1, 1), box(1, 0, 2, 1)).distance, 0.0, kExact);
  EXPECT_NEAR(convexDistance(box(0, 0, 1, 1), box(1, 1, 2, 2)).distance, 0.0, kExact);  // corner contact
}

TEST(ConvexDistance, PenetrationDepthIsLeastOverlap) {
  // Overlap 0.5 along x and 1.0 along y: the depth is 0.5.
  const ConvexDistance d = convexDistance(box(0, 0, 2, 2), box(1.5, 0.5, 3.5, 1.5));
  EXPECT_NEAR(d.distance, -0.5, kExact);
  EXPECT_NEAR(d.normal.x(), -1.0, kExact);
  EXPECT_NEAR(d.normal.dot(d.point_a - d.point_b), d.distance, kExact);
}

TEST(ConvexDistance, ContainedBodyDepth) {
  // A unit box inside [0, 10]^2 at [1, 2]^2 must move 2 to get out (left or down).
  const ConvexDistance d = convexDistance(box(1, 1, 2, 2), box(0, 0, 10, 10));
  EXPECT_NEAR(d.distance, -2.0, kExact);
}

TEST(ConvexDistance, SymmetricInMagnitude) {
  const auto a = box(0, 0, 2, 1);
  const std::vector<Point> tri{{4, 3}, {6, 3}, {5, 5}};
  EXPECT_NEAR(convexDistance(a, tri).distance, convexDistance(tri, a).distance, kExact);
}

TEST(BoundsExterior, InsideAndOutside) {
  const auto link = box(0, -1, 10, 1);
  EXPECT_NEAR(distanceToBoundsExterior(link, {-5, -5}, {12, 5}).distance, 2.0, kExact);
  const ConvexDistance out = distanceToBoundsExterior(link, {-5, -5}, {9, 5});
  EXPECT_NEAR(out.distance, -1.0, kExact);
  EXPECT_NEAR(out.normal.x(), -1.0, kExact);
}

}  // namespace
}  // namespace varplan::planar_polygon
