#pragma once
// Small URDFs written in tests: a probe body on one prismatic joint along x, so that
// distances to a fixed obstacle are hand-computable functions of q.
#include <string>

#include "varplan/plugin/geometry.h"
#include "varplan/plugin/plugin_registry.h"

namespace varplan::test {

/** A URDF whose only joint slides link "probe" along x over [-2, 2] m; `geometry` is the
 *  inner XML of the probe's <collision> (origin and geometry). */
inline std::string probeUrdf(const std::string& geometry) {
  return R"(<?xml version="1.0"?>
<robot name="probe">
  <link name="base"/>
  <link name="probe"><collision>)" +
         geometry + R"(</collision></link>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="probe"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
</robot>
)";
}

inline RobotSource probeSource(const std::string& geometry) {
  RobotSource source;
  source.file = "probe.urdf";
  source.text = probeUrdf(geometry);
  return source;
}

inline Body obstacle(Shape shape, const Eigen::Vector3d& at) {
  Body body{"obstacle", std::move(shape), Eigen::Isometry3d::Identity()};
  body.pose.translation() = at;
  return body;
}

}  // namespace varplan::test
