#pragma once
/** \file
 * \brief A link's spheres in a bounding-sphere tree, coordinates apart for the leaf loops.
 */
#include <vector>

#include <Eigen/Core>

namespace varplan::spheres {

/** \brief Spheres (structure of arrays, in tree order) under a binary tree of bounding spheres:
 *  a query skips every node whose bound cannot beat the best distance found so far. */
class SphereTree {
 public:
  SphereTree() = default;
  /** \param spheres centre x, y, z and radius, each. */
  explicit SphereTree(const std::vector<Eigen::Vector4d>& spheres);

  struct Node {
    Eigen::Vector3d centre;
    double radius;     ///< contains every sphere below
    int first, count;  ///< the spheres below, a range of the arrays
    int left = -1, right = -1;
  };
  std::size_t size() const { return r.size(); }
  const std::vector<Node>& nodes() const { return nodes_; }

  std::vector<double> x, y, z, r;
  double overestimate = 0.0;  ///< no point of the union lies farther than this from the solid

 private:
  int build(std::vector<Eigen::Vector4d>& spheres, int first, int count);
  std::vector<Node> nodes_;
};

}  // namespace varplan::spheres
