#include "fcl_kept_hull.h"

#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <memory>

namespace varplan::fcl_backend {
namespace {

/** The kept vertices as an FCL convex shape, rebuilt when a vertex was added since the last
 *  query. FCL 0.7's GJK scans a convex shape's vertices for support points, so the shape
 *  needs no faces. */
class FclKeptHull final : public hull::KeptHull {
 public:
  void add(const Eigen::Vector3d& vertex) override {
    vertices_->push_back(vertex);
    shape_.reset();
  }

  double distanceFrom(const Eigen::Vector3d& p) const override {
    if (!shape_) {
      shape_ =
          std::make_unique<fcl::Convexd>(std::make_shared<const std::vector<Eigen::Vector3d>>(*vertices_), 0,
                                         std::make_shared<const std::vector<int>>());
    }
    fcl::DistanceRequestd request;
    request.enable_nearest_points = true;
    request.gjk_solver_type = fcl::GST_INDEP;
    request.distance_tolerance = 1e-10;
    fcl::DistanceResultd result;
    Eigen::Isometry3d at_p = Eigen::Isometry3d::Identity();
    at_p.translation() = p;
    fcl::distance(&point_, at_p, shape_.get(), Eigen::Isometry3d::Identity(), request, result);
    if (result.min_distance <= 0.0) return 0.0;
    // The witness on the hull lies in it (the hull's frame is the world's): its distance from p
    // is never below the true one.
    return (p - result.nearest_points[1]).norm();
  }

 private:
  std::shared_ptr<std::vector<Eigen::Vector3d>> vertices_ = std::make_shared<std::vector<Eigen::Vector3d>>();
  mutable std::unique_ptr<fcl::Convexd> shape_;
  fcl::Sphered point_{0.0};
};

}  // namespace

ReducedHull reduceHull(const std::vector<Eigen::Vector3d>& hull, double tolerance) {
  FclKeptHull kept;
  return hull::reduceHull(hull, tolerance, kept);
}

}  // namespace varplan::fcl_backend
