// varplan compare-backends: several collision backends on one problem, side by side.
#include <nlohmann/json.hpp>

#include <chrono>
#include <iomanip>
#include <memory>

#include "varplan/backend_comparison.h"
#include "varplan/cli_support.h"
#include "varplan/command.h"
#include "varplan/guarded.h"
#include "varplan/pipeline/planner.h"
#include "varplan/plugin/path_utils.h"

namespace varplan::cli {
namespace {

struct CompareArguments {
  std::string problem;
  std::string backends;  ///< comma-separated; empty: every backend the robot supports
  std::vector<std::string> sets;
  int samples = 200;
  std::string json;
  bool plan = true;  ///< also plan with each backend and cross-check the paths
};

/** The backends compared, built on the problem's robot. */
struct Backends {
  std::vector<std::string> names;
  std::vector<std::unique_ptr<CollisionBackend>> owned;
  std::vector<const CollisionBackend*> pointers;
};

Backends makeBackends(const CompareArguments& args, const PluginRegistry& registry, const Problem& problem,
                      const Scene& scene) {
  Backends b;
  b.names = split(args.backends, ',');
  if (b.names.empty()) {
    b.names = scene.robot->isPlanar() ? std::vector<std::string>{"planar_polygon", "fcl", "bullet"}
                                      : std::vector<std::string>{"fcl", "bullet"};
  }
  CollisionOptions options;
  options.padding = problem.padding;
  for (const std::string& name : b.names) {
    b.owned.push_back(
        registry.createCollisionBackend(name, *scene.robot, problem.world, options, "--backends"));
    b.pointers.push_back(b.owned.back().get());
  }
  return b;
}

std::string describe(const CollisionBackend& backend, const DistanceResult& r) {
  auto name = [&](const BodyRef& ref) -> std::string {
    switch (ref.kind) {
      case BodyRef::Kind::RobotLink: return backend.robot().linkName(ref.index);
      case BodyRef::Kind::Obstacle: return backend.world().obstacles.at(std::size_t(ref.index)).name;
      case BodyRef::Kind::Bounds: return "bounds";
      default: return "-";
    }
  };
  return name(r.body_a) + "/" + name(r.body_b);
}

void reportTiming(const Backends& b, const BackendComparison& comparison, std::ostream& out,
                  nlohmann::json& report) {
  for (std::size_t k = 0; k < b.names.size(); ++k) {
    out << "  " << std::left << std::setw(16) << b.names[k] << std::right << std::fixed
        << std::setprecision(1) << std::setw(9) << comparison.timing[k].median_distance_us
        << " us distance+gradient " << std::setw(9) << comparison.timing[k].median_in_collision_us
        << " us collision check\n";
    report["timing"][b.names[k]] = {{"distance_us", comparison.timing[k].median_distance_us},
                                    {"in_collision_us", comparison.timing[k].median_in_collision_us}};
  }
  out << std::defaultfloat << std::setprecision(6)
      << "\nlargest distance spread where every backend is exact: " << comparison.max_exact_spread
      << "\nlargest distance spread where a backend approximates: " << comparison.max_approximate_spread
      << "\nlargest relative gradient difference (same closest pair, exact, separated): "
      << comparison.max_gradient_difference << "\n";
  report["max_exact_spread"] = comparison.max_exact_spread;
  report["max_approximate_spread"] = comparison.max_approximate_spread;
  report["max_gradient_difference"] = comparison.max_gradient_difference;
}

/** The ten widest disagreements, with what each backend saw. */
void reportWidest(const Backends& b, const BackendComparison& comparison, std::ostream& out) {
  std::vector<const ComparedSample*> widest;
  for (const ComparedSample& s : comparison.samples) widest.push_back(&s);
  std::sort(widest.begin(), widest.end(), [](auto* x, auto* y) { return x->spread > y->spread; });
  widest.resize(std::min<std::size_t>(widest.size(), 10));
  out << "\nwidest disagreements:\n";
  for (const ComparedSample* s : widest) {
    out << "  " << s->origin << " spread " << s->spread
        << (s->approximation.empty() ? "" : " [" + s->approximation + "]") << '\n';
    for (std::size_t k = 0; k < b.names.size(); ++k) {
      const DistanceResult& r = s->results[k];
      out << "    " << std::left << std::setw(16) << b.names[k] << std::right << " d=" << r.distance << " "
          << describe(*b.pointers[k], r) << " a=(" << r.point_a.transpose() << ") b=("
          << r.point_b.transpose() << ")\n";
    }
  }
}

nlohmann::json samplesJson(const Backends& b, const BackendComparison& comparison) {
  nlohmann::json samples = nlohmann::json::array();
  for (const ComparedSample& s : comparison.samples) {
    nlohmann::json row{{"origin", s.origin}, {"spread", s.spread}, {"approximation", s.approximation}};
    for (std::size_t k = 0; k < b.names.size(); ++k) {
      const DistanceResult& r = s.results[k];
      row["results"][b.names[k]] = {
          {"distance", r.distance},
          {"pair", describe(*b.pointers[k], r)},
          {"point_a", {r.point_a.x(), r.point_a.y(), r.point_a.z()}},
          {"point_b", {r.point_b.x(), r.point_b.y(), r.point_b.z()}},
          {"gradient", std::vector<double>(r.gradient.data(), r.gradient.data() + r.gradient.size())}};
    }
    samples.push_back(row);
  }
  return samples;
}

/** Plans with each backend and re-checks every path with every backend. */
void comparePlans(const CompareArguments& args, const PluginRegistry& registry, const Problem& problem,
                  const Scene& scene, const Backends& b, std::ostream& out, nlohmann::json& report) {
  out << "\nplan with each backend, every path re-checked by every backend (certified least distance):\n";
  for (const std::string& name : b.names) {
    std::vector<std::string> sets = args.sets;
    sets.push_back("plugins.collision=" + name);
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult result = plan(loadProblem(args.problem, sets), registry, PlanOptions{});
    const double seconds = secondsSince(t0);
    nlohmann::json row{{"status", toString(result.status)}, {"time_s", seconds}};
    out << "  " << std::left << std::setw(16) << name << std::right << toString(result.status);
    if (!result.path.empty()) {
      const Path path = toInternalPath(problem, *scene.robot, result.path);
      out << " length " << pathLength(result.path) << " in " << seconds << " s; least distance:";
      row["path_length"] = pathLength(result.path);
      for (std::size_t k = 0; k < b.names.size(); ++k) {
        const double d = PathChecker(*scene.robot, *b.pointers[k]).pathDistance(path).lower_bound;
        out << ' ' << b.names[k] << ' ' << d;
        row["checked_by"][b.names[k]] = d;
      }
    }
    out << '\n';
    report["plans"][name] = row;
  }
}

int runCompareBackends(const CompareArguments& args, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const PluginRegistry registry = loadRegistry();
    const Problem problem = loadProblem(args.problem, args.sets);
    const Scene scene = buildScene(problem, registry);
    const Backends b = makeBackends(args, registry, problem, scene);
    // Samples along the problem's own plan (with its own backend), then at random.
    const PlanResult reference = plan(problem, registry, PlanOptions{});
    Path along;
    if (!reference.path.empty()) {
      along = toInternalPath(problem, *scene.robot, reference.path);
      along = resamplePath(along, std::min<std::size_t>(50, std::max<std::size_t>(2, along.size() * 2)));
    }
    const BackendComparison comparison = compareBackends(b.pointers, along, args.samples, problem.rng_seed);
    nlohmann::json report{{"problem", args.problem}, {"backends", b.names}};
    out << "compare-backends " << args.problem << ": " << comparison.samples.size() << " configurations ("
        << along.size() << " along the " << reference.plugins.collision << " plan, " << args.samples
        << " random)\n\nquery time per backend (median):\n";
    reportTiming(b, comparison, out, report);
    reportWidest(b, comparison, out);
    report["samples"] = samplesJson(b, comparison);
    if (args.plan) comparePlans(args, registry, problem, scene, b, out, report);
    if (!args.json.empty()) writeFile(args.json, report.dump(2) + "\n", "--json");
    return 0;
  });
}

}  // namespace

Command addCompareBackendsCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArguments>();
  CLI::App* cmd = app.add_subcommand(
      "compare-backends",
      "distances, witnesses, gradients and plans of several collision backends side by side");
  cmd->add_option("problem", args->problem, "problem YAML file")->required();
  cmd->add_option("--backends", args->backends,
                  "comma-separated backends (default: planar_polygon,fcl,bullet or fcl,bullet)");
  cmd->add_option("--samples", args->samples, "random configurations (default 200)");
  cmd->add_option("--set", args->sets, "override a problem key: section.key=value")->take_all();
  cmd->add_option("--json", args->json, "also write every sample and result as JSON here");
  cmd->add_flag("!--no-plan", args->plan, "skip planning with each backend");
  return {cmd, [args](std::ostream& out, std::ostream& err) { return runCompareBackends(*args, out, err); }};
}

}  // namespace varplan::cli
