#pragma once
/** \file
 * \brief Validity of configurations and certified continuous checks of paths.
 */
#include <cstddef>
#include <vector>

#include "varplan/plugin/collision_backend.h"
#include "varplan/plugin/robot_model.h"
#include "varplan/plugin/termination.h"

namespace varplan {

/** \brief The least distance along a segment or path, certified from below. */
struct ContinuousDistance {
  double lower_bound = 0.0;  ///< the true minimum is >= this
  double upper_bound = 0.0;  ///< the least distance actually sampled
  Configuration argmin;      ///< where upper_bound was sampled
  std::size_t segment = 0;   ///< index of the segment (for paths)
  std::size_t evaluations = 0;
  bool collides() const { return upper_bound <= 0.0; }
};

/** \brief pathKeepsFrom()'s answer, and where the path failed it. */
struct PathVerdict {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  bool keeps = false;
  /** The segment whose check (or one of whose ends) refused the path; kNone when the path
   *  keeps, or was refused for its limits or for being empty. */
  std::size_t refused_segment = kNone;
};

/** \brief Answers "is q valid", "is this segment free" and "how close does this path come".
 *
 * Continuous checks rest on a Lipschitz bound: along the segment a + t (b - a),
 * no body point moves faster than R = sum_j r_j |b_j - a_j| (RobotModel::sweepBounds),
 * so d(t) >= (d(t0) + d(t1) - R (t1 - t0)) / 2 on [t0, t1]. Bisecting until that
 * bound is positive (or within tolerance of the sampled minimum) certifies the
 * whole continuous segment, not only its samples. On a piece, R is replaced by the
 * smaller rate its ends allow: the bounds rho_j(q) at the ends
 * (RobotModel::sweepBoundsAt) change by at most R (t1 - t0) across it, so the piece
 * sweeps no faster than (s(t0) + s(t1) + R |b - a|_1 (t1 - t0)) / 2, s = sum_j rho_j |dq_j|.
 * A backend whose model of the bodies reaches beyond them (CollisionBackend::robotModelReach)
 * widens every revolute joint's bound by that reach.
 */
class PathChecker {
 public:
  PathChecker(const RobotModel& robot, const CollisionBackend& backend);

  const RobotModel& robot() const { return robot_; }
  const CollisionBackend& backend() const { return backend_; }

  /** \brief The same checker, whose continuous checks end when `stop` says so: a segment
   *  still unresolved then is refused (not certified) and a segment distance keeps the bound
   *  it has. The pipeline hands seed planners one bound by seed_planner.time_limit, so a
   *  single long edge cannot outlast the limit. */
  PathChecker withStop(const Termination& stop) const;

  double distance(const Configuration& q) const;
  /** \brief Within the joint limits and collision-free (distance > 0). */
  bool isValid(const Configuration& q) const;

  /** \brief Certifies the continuous segment free, testing midpoints first (bisection order). */
  bool segmentFree(const Configuration& a, const Configuration& b) const;
  /** \brief Same, for a segment whose end distances are already known; with a clearance,
   *  certifies that the distance stays above it (not only above zero). A segment that
   *  comes within kAbsTolerance of the clearance may be refused (it is not certified). */
  bool segmentFree(const Configuration& a, double da, const Configuration& b, double db,
                   double clearance = 0.0) const;
  /** \brief Same, with a margin for the proof: every distance sampled stays above `sampled`
   *  and the whole segment is certified above `certified` (<= sampled). A segment that
   *  keeps `sampled` by a hair then costs no finer bisection than one that keeps
   *  `certified` by sampled - certified. */
  bool segmentKeeps(const Configuration& a, double da, const Configuration& b, double db, double sampled,
                    double certified) const;

  /** \brief Least distance along the segment, certified within
   *  max(abs_tolerance, rel_tolerance * |minimum|); stops early on a collision. */
  ContinuousDistance segmentDistance(const Configuration& a, const Configuration& b) const;
  /** \brief Same, with the end distances known, refining only to within tolerance of
   *  `known_upper` (a distance already attained elsewhere) where that is smaller. */
  ContinuousDistance segmentDistance(const Configuration& a, double da, const Configuration& b, double db,
                                     double known_upper) const;
  /** \brief Least distance along the whole continuous path (every point and segment). */
  ContinuousDistance pathDistance(const Path& path) const;
  /** \brief Same, refined only to within tolerance of `enough` where the path keeps it: a
   *  caller that needs min(least distance, enough) gets a certified bound of that cheaply. */
  ContinuousDistance pathDistance(const Path& path, double enough) const;
  /** \brief Whether every point is within limits and the whole continuous path is free
   *  (its distance certified above `clearance`, zero by default). */
  bool pathFree(const Path& path, double clearance = 0.0) const;
  /** \brief Same with a margin for the proof, as segmentKeeps(): every point within limits,
   *  every distance sampled above `sampled`, the whole path certified above `certified`. */
  bool pathKeeps(const Path& path, double sampled, double certified) const;
  /** \brief pathKeeps(), checking segment `first` (its ends, then the segment) before the rest
   *  (kNone: in order), and saying which segment refused. A caller that checks a run of
   *  nearby paths (the relaxation's halved steps) looks first where the last one failed:
   *  the answer is the same whatever `first` is, only sooner. */
  PathVerdict pathKeepsFrom(const Path& path, double sampled, double certified, std::size_t first) const;

  static constexpr double kAbsTolerance = 1e-4;  ///< contract: certified within 1e-4 absolute
  static constexpr double kRelTolerance = 1e-3;  ///< ... or 1e-3 relative
  /** Evaluations per segment before a check gives up refining (bound stays certified). */
  static constexpr std::size_t kMaxEvaluationsPerSegment = 2'000'000;
  /** Evaluations between two looks at the stop condition (a clock read each). */
  static constexpr std::size_t kEvaluationsPerStopCheck = 4;

 private:
  /** sum_j rho_j(q) travel_j (RobotModel::sweepBoundsAt, no more than the global bounds). */
  double localRate(const std::vector<Eigen::Isometry3d>& link_poses, const Eigen::VectorXd& travel) const;
  double localRate(const Configuration& q, const Eigen::VectorXd& travel) const;
  /** The distance at q and the local rate there, from one forward kinematics. */
  double sample(const Configuration& q, const Eigen::VectorXd& travel, double& rate) const;
  /** The distance at every point, on the worker pool; those `known` holds (not NaN) kept. */
  std::vector<double> pointDistances(const Path& path, std::vector<double> known) const;
  /** Whether the stop condition holds, looked at every kEvaluationsPerStopCheck evaluations. */
  bool outOfTime(std::size_t evaluations) const;

  const RobotModel& robot_;
  const CollisionBackend& backend_;
  Eigen::VectorXd sweep_bounds_;  ///< the robot's, widened by the backend's model reach
  Eigen::VectorXd model_reach_;   ///< CollisionBackend::robotModelReach() on revolute joints
  Termination stop_;              ///< none unless withStop() set one
};

}  // namespace varplan
