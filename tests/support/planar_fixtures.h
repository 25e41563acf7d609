#pragma once
// Planar chains and worlds built in code for tests.
#include <memory>
#include <numbers>
#include <vector>

#include "planar_chain_model.h"
#include "planar_polygon_backend.h"

namespace varplan::test {

inline double deg(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

inline std::unique_ptr<planar_chain::PlanarChainModel> makeChain(std::vector<double> lengths,
                                                                 double width = 2.0,
                                                                 std::vector<JointLimit> limits = {}) {
  planar_chain::ChainSpec spec;
  spec.link_lengths = std::move(lengths);
  spec.link_width = width;
  spec.joint_limits = std::move(limits);
  return std::make_unique<planar_chain::PlanarChainModel>(spec);
}

inline Body polygonBody(std::vector<Eigen::Vector2d> vertices, const std::string& name = "obstacle") {
  return Body{name, Polygon{std::move(vertices)}, Eigen::Isometry3d::Identity()};
}

inline Body square(double x0, double y0, double side, const std::string& name = "square") {
  return polygonBody({{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}}, name);
}

}  // namespace varplan::test
