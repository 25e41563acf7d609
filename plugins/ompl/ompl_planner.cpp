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

#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <numbers>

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

/** Motions certified by varplan's continuous check, not OMPL's discrete sampling. */
class CertifiedMotionValidator final : public ob::MotionValidator {
 public:
  CertifiedMotionValidator(const ob::SpaceInformationPtr& si, const PathChecker& checker, int dof)
      : ob::MotionValidator(si), checker_(checker), dof_(dof) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Configuration a = toConfiguration(s1, dof_), b = toConfiguration(s2, dof_);
    return checker_.robot().withinLimits(b) && checker_.segmentFree(a, b);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last) const override {
    if (checkMotion(s1, s2)) return true;
    // The last valid fraction, by bisection on the certified check of the prefix.
    const Configuration a = toConfiguration(s1, dof_), b = toConfiguration(s2, dof_);
    double good = 0.0, bad = 1.0;
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (good + bad);
      (checker_.segmentFree(a, a + mid * (b - a)) ? good : bad) = mid;
    }
    if (last.first != nullptr) toState(a + good * (b - a), last.first);
    last.second = good;
    return false;
  }

 private:
  const PathChecker& checker_;
  int dof_;
};

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : planners()) names.push_back(name);
  return names;
}

std::vector<ParameterSpec> omplParameters() {
  return {{"planner", std::string("RRTConnect"), "an OMPL geometric planner: RRTConnect, RRT, RRTstar, ...",
           ParameterUnit::None},
          {"simplify", std::string("none"), "OMPL's PathSimplifier afterwards: none, default or max",
           ParameterUnit::None},
          {"range", 0.0, "the planner's step range in joint space (angle_unit); 0: OMPL's default",
           ParameterUnit::Angle}};
}

SeedResult OmplPlanner::doPlan(const SeedPlannerRequest& request) {
  const std::string name = request.parameters.getString("planner");
  const auto found = planners().find(name);
  if (found == planners().end()) {
    std::string known;
    for (const std::string& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(request.parameters.where("planner"),
                     "unknown OMPL planner '" + name + "' (known: " + known + ")");
  }
  const std::string simplify = request.parameters.getString("simplify");
  if (simplify != "none" && simplify != "default" && simplify != "max") {
    throw InputError(request.parameters.where("simplify"), "simplify must be none, default or max");
  }
  const double range = request.parameters.getDouble("range");

  static std::once_flag seeded;
  std::call_once(seeded, [&request] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(request.rng_seed));
  });

  const PathChecker& checker = request.checker;
  const int dof = checker.robot().dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
  for (int j = 0; j < dof; ++j) {
    const JointLimit limit = checker.robot().jointLimit(j);
    bounds.setLow(unsigned(j), std::isfinite(limit.lower) ? limit.lower : -std::numbers::pi);
    bounds.setHigh(unsigned(j), std::isfinite(limit.upper) ? limit.upper : std::numbers::pi);
  }
  space->setBounds(bounds);
  // OMPL 1.5.2's default projection of spaces of dimension <= 2 copies bytes as elements
  // and aborts projection planners (SBL, KPIECE): project onto the first joints instead.
  ob::ProjectionEvaluatorPtr projection;
  if (dof <= 2) {
    std::vector<unsigned> axes{0};
    if (dof == 2) axes.push_back(1);
    projection = std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space, axes);
  }
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  setup.setStateValidityChecker(
      [&checker, dof](const ob::State* state) { return checker.isValid(toConfiguration(state, dof)); });
  si->setMotionValidator(std::make_shared<CertifiedMotionValidator>(si, checker, dof));
  ob::ScopedState<> start(space), goal(space);
  toState(request.start, start.get());
  toState(request.goal, goal.get());
  setup.setStartAndGoalStates(start, goal);
  setup.getProblemDefinition()->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(si));
  ob::PlannerPtr planner = found->second(si);
  if (projection) {
    // Handed to each projection planner directly: the space's setup() re-registers its own default.
    if (auto* p = dynamic_cast<og::SBL*>(planner.get())) p->setProjectionEvaluator(projection);
    if (auto* p = dynamic_cast<og::KPIECE1*>(planner.get())) p->setProjectionEvaluator(projection);
    if (auto* p = dynamic_cast<og::BKPIECE1*>(planner.get())) p->setProjectionEvaluator(projection);
    if (auto* p = dynamic_cast<og::LBKPIECE1*>(planner.get())) p->setProjectionEvaluator(projection);
  }
  if (range > 0.0 && planner->params().hasParam("range"))
    planner->params().setParam("range", std::to_string(range));
  setup.setPlanner(planner);
  setup.setup();

  const Termination& termination = request.termination;
  const ob::PlannerTerminationCondition stop([&termination] { return termination.shouldStop(); });
  const ob::PlannerStatus status = setup.solve(stop);

  SeedResult result;
  ompl::base::PlannerData data(si);
  setup.getPlannerData(data);
  result.milestones = data.numVertices();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = termination.cancelled() ? SeedStatus::Cancelled : SeedStatus::TimeLimit;
    result.message = "OMPL " + name + ": " + status.asString();
    return result;
  }
  og::PathGeometric& path = setup.getSolutionPath();
  if (simplify != "none") {
    og::PathSimplifier simplifier(si);
    if (simplify == "max") {
      simplifier.simplifyMax(path);
    } else {
      simplifier.simplify(
          path, ob::PlannerTerminationCondition([&termination] { return termination.shouldStop(); }));
    }
  }
  for (std::size_t k = 0; k < path.getStateCount(); ++k)
    result.path.push_back(toConfiguration(path.getState(k), dof));
  // Exactly the requested ends (OMPL copies them; this guards against any rounding).
  result.path.front() = request.start;
  result.path.back() = request.goal;
  result.status = SeedStatus::Found;
  if (!anytime(name)) return result;
  result.message = "OMPL " + name + " ran to the time limit, improving its solution";
  return result;
}

}  // namespace varplan::ompl_seed
