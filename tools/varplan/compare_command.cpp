#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "varplan/backend_comparison.h"
#include "varplan/guarded.h"
#include "varplan/pipeline/planner.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/path_utils.h"
#include "varplan/spatial_commands.h"

namespace varplan::cli {
namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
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

}  // namespace

int runCompareBackends(const CompareArguments& args, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    PluginRegistry registry;
    registry.loadFrom(PluginRegistry::defaultSearchPath());
    const Problem problem = loadProblem(args.problem, args.sets);
    const Scene scene = buildScene(problem, registry);
    std::vector<std::string> names = split(args.backends);
    if (names.empty()) {
      names = scene.robot->isPlanar() ? std::vector<std::string>{"planar_polygon", "fcl", "bullet"}
                                      : std::vector<std::string>{"fcl", "bullet"};
    }
    CollisionOptions options;
    options.padding = problem.padding;
    std::vector<std::unique_ptr<CollisionBackend>> backends;
    std::vector<const CollisionBackend*> pointers;
    for (const std::string& name : names) {
      backends.push_back(
          registry.createCollisionBackend(name, *scene.robot, problem.world, options, "--backends"));
      pointers.push_back(backends.back().get());
    }

    // Samples along the problem's own plan (with its own backend), then at random.
    PlanOptions quiet;
    const PlanResult reference = plan(problem, registry, quiet);
    Path along;
    if (!reference.path.empty()) {
      along = toInternalPath(problem, *scene.robot, reference.path);
      along = resamplePath(along, std::min<std::size_t>(50, std::max<std::size_t>(2, along.size() * 2)));
    }
    const BackendComparison comparison = compareBackends(pointers, along, args.samples, problem.rng_seed);

    nlohmann::json report;
    report["problem"] = args.problem;
    report["backends"] = names;
    out << "compare-backends " << args.problem << ": " << comparison.samples.size() << " configurations ("
        << along.size() << " along the " << reference.plugins.collision << " plan, " << args.samples
        << " random)\n\nquery time per backend (median):\n";
    for (std::size_t k = 0; k < names.size(); ++k) {
      out << "  " << std::left << std::setw(16) << names[k] << std::right << std::fixed
          << std::setprecision(1) << std::setw(9) << comparison.timing[k].median_distance_us
          << " us distance+gradient " << std::setw(9) << comparison.timing[k].median_in_collision_us
          << " us collision check\n";
      report["timing"][names[k]] = {{"distance_us", comparison.timing[k].median_distance_us},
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

    // The ten widest disagreements, with what each backend saw.
    std::vector<const ComparedSample*> widest;
    for (const ComparedSample& s : comparison.samples) widest.push_back(&s);
    std::sort(widest.begin(), widest.end(), [](auto* a, auto* b) { return a->spread > b->spread; });
    widest.resize(std::min<std::size_t>(widest.size(), 10));
    out << "\nwidest disagreements:\n";
    for (const ComparedSample* s : widest) {
      out << "  " << s->origin << " spread " << s->spread
          << (s->approximation.empty() ? "" : " [" + s->approximation + "]") << '\n';
      for (std::size_t k = 0; k < names.size(); ++k) {
        const DistanceResult& r = s->results[k];
        out << "    " << std::left << std::setw(16) << names[k] << std::right << " d=" << r.distance << " "
            << describe(*pointers[k], r) << " a=(" << r.point_a.transpose() << ") b=("
            << r.point_b.transpose() << ")\n";
      }
    }
    nlohmann::json samples = nlohmann::json::array();
    for (const ComparedSample& s : comparison.samples) {
      nlohmann::json row{{"origin", s.origin}, {"spread", s.spread}, {"approximation", s.approximation}};
      for (std::size_t k = 0; k < names.size(); ++k) {
        const DistanceResult& r = s.results[k];
        row["results"][names[k]] = {
            {"distance", r.distance},
            {"pair", describe(*pointers[k], r)},
            {"point_a", {r.point_a.x(), r.point_a.y(), r.point_a.z()}},
            {"point_b", {r.point_b.x(), r.point_b.y(), r.point_b.z()}},
            {"gradient", std::vector<double>(r.gradient.data(), r.gradient.data() + r.gradient.size())}};
      }
      samples.push_back(row);
    }
    report["samples"] = samples;

    if (args.plan) {
      out << "\nplan with each backend, every path re-checked by every backend (certified least distance):\n";
      for (const std::string& name : names) {
        std::vector<std::string> sets = args.sets;
        sets.push_back("plugins.collision=" + name);
        const Problem variant = loadProblem(args.problem, sets);
        const auto t0 = std::chrono::steady_clock::now();
        const PlanResult result = plan(variant, registry, quiet);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        nlohmann::json row{{"status", toString(result.status)}, {"time_s", seconds}};
        out << "  " << std::left << std::setw(16) << name << std::right << toString(result.status);
        if (!result.path.empty()) {
          const Path path = toInternalPath(problem, *scene.robot, result.path);
          out << " length " << pathLength(result.path) << " in " << seconds << " s; least distance:";
          row["path_length"] = pathLength(result.path);
          for (std::size_t k = 0; k < names.size(); ++k) {
            const PathChecker checker(*scene.robot, *pointers[k]);
            const double d = checker.pathDistance(path).lower_bound;
            out << ' ' << names[k] << ' ' << d;
            row["checked_by"][names[k]] = d;
          }
        }
        out << '\n';
        report["plans"][name] = row;
      }
    }
    if (!args.json.empty()) {
      std::ofstream file(args.json);
      if (!file || !(file << report.dump(2) << '\n'))
        throw InputError("--json " + args.json, "cannot write the file");
    }
    return 0;
  });
}

}  // namespace varplan::cli
