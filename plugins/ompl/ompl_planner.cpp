#include "ompl_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <numbers>

#include "run_seeds.h"
#include "varplan/plugin/errors.h"

namespace varplan::ompl_seed {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <typename T>
Factory make() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<T>(si); };
}

const std::map<std::string, Factory>& planners() {
  static const std::map<std::string, Factory> table{{"RRTConnect", make<og::RRTConnect>()},
                                                    {"RRT", make<og::RRT>()},
                                                    {"RRTstar", make<og::RRTstar>()},
                                                    {"InformedRRTstar", make<og::InformedRRTstar>()},
                                                    {"BITstar", make<og::BITstar>()},
                                                    {"SBL", make<og::SBL>()},
                                                    {"PRM", make<og::PRM>()},
                                                    {"PRMstar", make<og::PRMstar>()},
                                                    {"LazyPRM", make<og::LazyPRM>()},
                                                    {"KPIECE1", make<og::KPIECE1>()},
                                                    {"BKPIECE1", make<og::BKPIECE1>()},
                                                    {"LBKPIECE1", make<og::LBKPIECE1>()},
                                                    {"EST", make<og::EST>()},
                                                    {"BiEST", make<og::BiEST>()}};
  return table;
}

/** Planners that keep improving until the time limit rather than stopping at a solution. */
bool anytime(const std::string& name) {
  return name == "RRTstar" || name == "InformedRRTstar" || name == "BITstar" || name == "PRMstar" ||
         name == "PRM";
}

Configuration toConfiguration(const ob::State* state, int dof) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(values, dof);
}

void toState(const Configuration& q, ob::State* state) {
  auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (Eigen::Index j = 0; j < q.size(); ++j) values[j] = q[j];
}

/** Holds the first exception a check threw inside OMPL, which is not exception-safe (it leaks
 *  what its planners allocated): the check answers "invalid", the search is told to stop, and
 *  the exception is rethrown once OMPL has returned. */
class FaultCarrier {
 public:
  template <typename Check>
  bool guard(Check&& check) {
    if (failed()) return false;
    try {
      return check();
    } catch (...) {
      const std::lock_guard lock(mutex_);
      if (!fault_) fault_ = std::current_exception();
      failed_ = true;
      return false;
    }
  }
  bool failed() const { return failed_.load(); }
  void rethrow() const {
    if (failed()) std::rethrow_exception(fault_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr fault_;
  std::atomic<bool> failed_{false};
};

/** Motions certified by varplan's continuous check, not OMPL's discrete sampling. */
class CertifiedMotionValidator final : public ob::MotionValidator {
 public:
  CertifiedMotionValidator(const ob::SpaceInformationPtr& si, const PathChecker& checker, int dof,
                           FaultCarrier& faults)
      : ob::MotionValidator(si), checker_(checker), dof_(dof), faults_(faults) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Configuration a = toConfiguration(s1, dof_), b = toConfiguration(s2, dof_);
    return faults_.guard([&] { return checker_.robot().withinLimits(b) && checker_.segmentFree(a, b); });
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last) const override {
    if (checkMotion(s1, s2)) return true;
    // The last valid fraction, by bisection on the certified check of the prefix.
    const Configuration a = toConfiguration(s1, dof_), b = toConfiguration(s2, dof_);
    double good = 0.0, bad = 1.0;
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (good + bad);
      (faults_.guard([&] { return checker_.segmentFree(a, a + mid * (b - a)); }) ? good : bad) = mid;
    }
    if (last.first != nullptr) toState(a + good * (b - a), last.first);
    last.second = good;
    return false;
  }

 private:
  const PathChecker& checker_;
  int dof_;
  FaultCarrier& faults_;
};

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : planners()) names.push_back(name);
  return names;
}

std::vector<ParameterSpec> omplParameters() {
  return {
      ParameterSpec{"planner", std::string("RRTConnect"), "an OMPL geometric planner"}.oneOf(plannerNames()),
      ParameterSpec{"simplify", std::string("none"), "OMPL's PathSimplifier afterwards"}.oneOf(
          {"none", "default", "max"}),
      ParameterSpec{"range", 0.0, "the planner's step range in joint space (angle_unit); 0: OMPL's default",
                    ParameterUnit::Angle}
          .atLeast(0.0)};
}

namespace {

/** Planners that make no generator while they search but their samplers, through the space's
 *  allocator (read in OMPL's RRTConnect::solve): they search without the lock, side by side with
 *  other runs (RunSeeds keeps their draws). The others hold it to the end of their run. */
bool searchesUnlocked(const std::string& name) {
  return name == "RRTConnect";
}

/** Enough seeds for the generators a run makes after it lets go of the lock: one sampler for
 *  RRTConnect's search, the simplifier and the samplers it may make to repair a path. */
constexpr std::size_t kReservedSeeds = 64;

std::uint_fast32_t omplSeed(std::uint64_t rng_seed) {
  const auto folded = static_cast<std::uint32_t>(rng_seed ^ (rng_seed >> 32));
  return folded == 0 ? 0x9E3779B9u : folded;  // OMPL refuses 0
}

/** The joint box (unbounded joints in [-pi, pi]) with a projection OMPL 1.5.2 can use. */
std::shared_ptr<ob::RealVectorStateSpace> jointSpace(const RobotModel& robot) {
  const int dof = robot.dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
  for (int j = 0; j < dof; ++j) {
    const JointLimit limit = robot.jointLimit(j);
    bounds.setLow(unsigned(j), std::isfinite(limit.lower) ? limit.lower : -std::numbers::pi);
    bounds.setHigh(unsigned(j), std::isfinite(limit.upper) ? limit.upper : std::numbers::pi);
  }
  space->setBounds(bounds);
  return space;
}

/** OMPL 1.5.2's default projection of spaces of dimension <= 2 copies bytes as elements and
 *  aborts projection planners (SBL, KPIECE): they project onto the first joints instead. */
void fixSmallProjection(const std::shared_ptr<ob::RealVectorStateSpace>& space,
                        const ob::PlannerPtr& planner) {
  const unsigned dof = space->getDimension();
  if (dof > 2) return;
  std::vector<unsigned> axes{0};
  if (dof == 2) axes.push_back(1);
  const auto projection = std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space, axes);
  // Handed to each projection planner directly: the space's setup() re-registers its own default.
  if (auto* p = dynamic_cast<og::SBL*>(planner.get())) p->setProjectionEvaluator(projection);
  if (auto* p = dynamic_cast<og::KPIECE1*>(planner.get())) p->setProjectionEvaluator(projection);
  if (auto* p = dynamic_cast<og::BKPIECE1*>(planner.get())) p->setProjectionEvaluator(projection);
  if (auto* p = dynamic_cast<og::LBKPIECE1*>(planner.get())) p->setProjectionEvaluator(projection);
}

/** A SimpleSetup with varplan's validity and certified motion checks and the planner chosen. */
std::unique_ptr<og::SimpleSetup> makeSetup(const SeedPlannerRequest& request, FaultCarrier& faults,
                                           const std::shared_ptr<RunSeeds>& seeds) {
  const PathChecker& checker = request.checker;
  const int dof = checker.robot().dof();
  const auto space = jointSpace(checker.robot());
  reseededSamplers(*space, seeds);
  auto setup = std::make_unique<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr si = setup->getSpaceInformation();
  setup->setStateValidityChecker([&checker, &faults, dof](const ob::State* state) {
    return faults.guard([&] { return checker.isValid(toConfiguration(state, dof)); });
  });
  si->setMotionValidator(std::make_shared<CertifiedMotionValidator>(si, checker, dof, faults));
  ob::ScopedState<> start(space), goal(space);
  toState(request.start, start.get());
  toState(request.goal, goal.get());
  setup->setStartAndGoalStates(start, goal);
  setup->getProblemDefinition()->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(si));
  ob::PlannerPtr planner = planners().at(request.parameters.getString("planner"))(si);
  fixSmallProjection(space, planner);
  const double range = request.parameters.getDouble("range");
  if (range > 0.0 && planner->params().hasParam("range"))
    planner->params().setParam("range", std::to_string(range));
  setup->setPlanner(planner);
  setup->setup();
  return setup;
}

/** OMPL's status, one to one: only an exact solution is a seed. */
SeedStatus seedStatus(const ob::PlannerStatus& status, const Termination& termination) {
  switch (ob::PlannerStatus::StatusType(status)) {
    case ob::PlannerStatus::EXACT_SOLUTION: return SeedStatus::Found;
    case ob::PlannerStatus::APPROXIMATE_SOLUTION: return SeedStatus::Approximate;
    case ob::PlannerStatus::TIMEOUT:
      return termination.cancelled() ? SeedStatus::Cancelled : SeedStatus::TimeLimit;
    case ob::PlannerStatus::INVALID_START: return SeedStatus::InvalidStart;
    case ob::PlannerStatus::INVALID_GOAL: return SeedStatus::InvalidGoal;
    default: return SeedStatus::PlannerFailure;  // unknown, unrecognized goal type, crash, abort
  }
}

void simplify(og::SimpleSetup& setup, const std::string& how, const Termination& termination,
              RunSeeds& seeds) {
  if (how == "none") return;
  const std::unique_ptr<og::PathSimplifier> simplifier =
      reseededSimplifier(setup.getSpaceInformation(), seeds);
  og::PathGeometric& path = setup.getSolutionPath();
  if (how == "max") {
    simplifier->simplifyMax(path);
  } else {
    simplifier->simplify(
        path, ob::PlannerTerminationCondition([&termination] { return termination.shouldStop(); }));
  }
}

}  // namespace

SeedResult OmplPlanner::doPlan(const SeedPlannerRequest& request) {
  const std::string& name = request.parameters.getString("planner");
  static std::once_flag quiet;  // once: runs searching on other threads read the level
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
  std::unique_lock lock(RunSeeds::runLock());
  ompl::RNG::setSeed(omplSeed(request.rng_seed));
  FaultCarrier faults;
  const auto seeds = std::make_shared<RunSeeds>();
  const std::unique_ptr<og::SimpleSetup> setup = makeSetup(request, faults, seeds);
  if (searchesUnlocked(name)) {
    seeds->reserve(kReservedSeeds);
    lock.unlock();
  }
  const Termination& termination = request.termination;
  const ob::PlannerStatus status = setup->solve(ob::PlannerTerminationCondition(
      [&termination, &faults] { return termination.shouldStop() || faults.failed(); }));
  faults.rethrow();
  SeedResult result;
  ompl::base::PlannerData data(setup->getSpaceInformation());
  setup->getPlannerData(data);
  result.milestones = data.numVertices();
  result.status = seedStatus(status, termination);
  if (result.status != SeedStatus::Found) {
    result.message = "OMPL " + name + ": " + status.asString();
    return result;
  }
  simplify(*setup, request.parameters.getString("simplify"), termination, *seeds);
  faults.rethrow();
  const og::PathGeometric& path = setup->getSolutionPath();
  const int dof = request.checker.robot().dof();
  for (std::size_t k = 0; k < path.getStateCount(); ++k)
    result.path.push_back(toConfiguration(path.getState(k), dof));
  // Exactly the requested ends (OMPL copies them; this guards against any rounding).
  result.path.front() = request.start;
  result.path.back() = request.goal;
  if (anytime(name)) result.message = "OMPL " + name + " ran to the time limit, improving its solution";
  return result;
}

}  // namespace varplan::ompl_seed
