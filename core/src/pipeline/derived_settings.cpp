// Settings the problem leaves unset, derived from the problem itself so that the defaults
// serve problems nobody tuned for (docs/defaults.md says why each rule is what it is).
#include <algorithm>
#include <cmath>

#include "pipeline_internal.h"

namespace varplan::detail {
namespace {

constexpr double kSpatialClearance = 0.02;      // metres: the 2 cm for arms of about 1 m
constexpr double kPlanarClearanceShare = 0.02;  // of a planar chain's reach: the same 2 %
constexpr double kPaperC1 = 1.0e30;             // the paper's c1 (Section 3)
constexpr int kFewestMeshPoints = 16;
constexpr int kMostMeshPoints = 40;  // measured on the tune half: 80 gave 9 % shorter paths at 1.7x the time

}  // namespace

Eigen::VectorXd jointWeights(const Problem& problem, const RobotModel& robot) {
  const std::vector<double>& w = problem.variational.weights;
  return w.empty() ? Eigen::VectorXd(Eigen::VectorXd::Ones(robot.dof()))
                   : Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(w.data(), robot.dof()));
}

double effectiveClearance(const Problem& problem, const RobotModel& robot) {
  if (problem.clearance) return *problem.clearance;
  if (problem.pipeline == PipelinePreset::Paper) return 0.0;
  if (!robot.isPlanar()) return kSpatialClearance;
  const Eigen::VectorXd sweep = robot.sweepBounds();
  return sweep.size() > 0 ? kPlanarClearanceShare * sweep.maxCoeff() : 0.0;
}

PotentialConstants potentialConstants(const Problem& problem, const RobotModel& robot,
                                      const Configuration& start, const Configuration& goal) {
  const VariationalOptions& v = problem.variational;
  const double clearance = effectiveClearance(problem, robot);
  PotentialConstants constants;
  constants.c2 = v.c2;
  const bool derive = problem.pipeline == PipelinePreset::Default && clearance > 0.0;
  // d0 = sqrt(2) clearance: the repulsion peaks at the clearance (peakForceDistance), where
  // the relaxation's floor then lies, and is down to e^-2 of c1 at twice it.
  constants.d0 = v.d0.value_or(derive ? std::sqrt(2.0) * clearance : defaultD0(robot));
  if (v.c1) {
    constants.c1 = *v.c1;
  } else if (derive) {
    // The kinetic energy of the straight segment, 1/2 |goal - start|_W^2 over u in [0, 1]:
    // P then weighs as much as the shortest conceivable path, whatever the units and scale.
    const Eigen::VectorXd weights = jointWeights(problem, robot);
    const Eigen::VectorXd delta = goal - start;
    constants.c1 = std::max(0.5 * delta.dot(weights.cwiseProduct(delta)), 1e-6);
  } else {
    constants.c1 = kPaperC1;
  }
  return constants;
}

int meshPointsFor(const Problem& problem, const RobotModel& robot, const Path& path) {
  if (problem.variational.mesh_points) return *problem.variational.mesh_points;
  if (problem.pipeline == PipelinePreset::Paper) return 0;  // the seed's own milestones
  const double clearance = effectiveClearance(problem, robot);
  if (!(clearance > 0.0)) return 0;
  // About one mesh point per clearance of body motion, so the potential sees every approach.
  const Eigen::VectorXd sweep = robot.sweepBounds();
  double swept = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) swept += sweep.dot((path[k + 1] - path[k]).cwiseAbs());
  const double wanted = std::ceil(swept / clearance) + 1.0;
  const int points = static_cast<int>(std::clamp(wanted, double{kFewestMeshPoints}, double{kMostMeshPoints}));
  // Never fewer than the path's own vertices: resampling to fewer would cut its corners.
  return std::max(points, static_cast<int>(path.size()));
}

}  // namespace varplan::detail
