// An example seed planner: start -> a user-given via configuration -> goal, each
// segment certified by the core's continuous check.
#include <varplan/plugin/errors.h>
#include <varplan/plugin/path_utils.h>
#include <varplan/plugin/plugin_api.h>

namespace {

class ViaPointPlanner final : public varplan::SeedPlanner {
 protected:
  varplan::SeedResult doPlan(const varplan::SeedPlannerRequest& request) override {
    const std::vector<double>& via_values = request.parameters.getVector("via");
    if (static_cast<Eigen::Index>(via_values.size()) != request.start.size()) {
      throw varplan::InputError(request.parameters.where("via"), "via needs one value per joint");
    }
    const varplan::Configuration via =
        Eigen::Map<const Eigen::VectorXd>(via_values.data(), static_cast<Eigen::Index>(via_values.size()));
    varplan::SeedResult result;
    result.milestones = 3;
    const varplan::PathChecker& checker = request.checker;
    if (!checker.isValid(via) || !checker.segmentFree(request.start, via) ||
        !checker.segmentFree(via, request.goal)) {
      result.status = varplan::SeedStatus::Infeasible;
      result.message = "the path through the via point is blocked";
      return result;
    }
    result.status = varplan::SeedStatus::Found;
    result.path = {request.start, via, request.goal};
    return result;
  }
};

}  // namespace

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addSeedPlanner(
      "via_point", "start, then a given via configuration, then goal (out-of-tree example)",
      {{"via", std::vector<double>{}, "the via configuration, in angle_unit", varplan::ParameterUnit::Angle}},
      [] { return std::make_unique<ViaPointPlanner>(); });
}
