#pragma once
/** \file
 * \brief Closest points on triangles, and a bounding-volume tree over a triangle soup.
 */
#include <array>
#include <vector>

#include <Eigen/Core>

namespace varplan::spheres {

/** \brief The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection 5.1.5). */
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/** \brief Axis-aligned boxes over triangles, split at the median centroid: nearest-point
 *  queries visit only the boxes that can hold a point nearer than the best so far. */
class TriangleTree {
 public:
  TriangleTree(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles);

  struct Nearest {
    double distance;  ///< unsigned
    Eigen::Vector3d point;
  };
  /** \brief The nearest point of the surface to p. */
  Nearest nearest(const Eigen::Vector3d& p) const;

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0, count = 0;  ///< leaves: a range of order_
    int left = -1, right = -1;
  };
  int build(int first, int count, std::vector<Eigen::Vector3d>& centroids);
  void search(int node, const Eigen::Vector3d& p, Nearest& best) const;

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace varplan::spheres
