#include <cmath>

#include "motion_sections.h"
#include "varplan/kit/loading/input_file.h"
#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/pipeline/problem.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace fs = std::filesystem;
namespace {

void applyOverride(YAML::Node& root, const std::string& argument) {
  auto [path, value] = parseOverride(argument);
  std::vector<std::string> keys;
  for (std::size_t begin = 0;;) {
    const std::size_t dot = path.find('.', begin);
    keys.push_back(path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin));
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  // Walk down the maps that exist; below the first missing key build the rest anew.
  YAML::Node current = root;
  std::string walked;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (!current.IsMap()) {
      throw InputError("--set " + argument,
                       "'" + walked + "' is not a map, so it has no key '" + keys[k] + "'");
    }
    if (k + 1 == keys.size() || !current[keys[k]]) {
      YAML::Node subtree = value;
      for (std::size_t inner = keys.size() - 1; inner > k; --inner) {
        YAML::Node parent(YAML::NodeType::Map);
        parent[keys[inner]] = subtree;
        subtree.reset(parent);
      }
      current[keys[k]] = subtree;
      return;
    }
    YAML::Node next = current[keys[k]];
    current.reset(next);
    walked += (walked.empty() ? "" : ".") + keys[k];
  }
}

fs::path relativeTo(const fs::path& folder, const std::string& value) {
  const fs::path path(value);
  return path.is_absolute() ? path : folder / path;
}

/** `pipeline` and `clearance`: read before the plugins, whose defaults the pipeline sets. */
void readPipeline(const detail::Fields& doc, Problem& problem) {
  const std::string word = doc.string("pipeline", toString(problem.pipeline));
  const std::optional<PipelinePreset> preset = parsePipeline(word);
  if (!preset) doc.fail("pipeline", "must be 'default' or 'paper', got '" + word + "'");
  problem.pipeline = *preset;
  if (problem.pipeline == PipelinePreset::Paper) {
    problem.plugins.seed = "sbl";  // the paper's pipeline: SBL seed, no shortener, its constants
    problem.plugins.shortener = "none";
    problem.variational.hessian = HessianKind::FiniteDifferences;  // the paper's full Newton Jacobian
  }
  if (doc.has("clearance")) {
    problem.clearance = doc.number("clearance");
    if (!(*problem.clearance >= 0.0) || !std::isfinite(*problem.clearance))
      doc.fail("clearance", "must be a finite length >= 0 (world units)");
  }
}

void readPlugins(const detail::Fields& doc, Problem& problem) {
  if (!doc.has("plugins")) return;
  const detail::Fields plugins = doc.map("plugins");
  plugins.allowOnly({"robot", "collision", "seed", "solver", "shortener"});
  problem.plugins.robot = plugins.string("robot", problem.plugins.robot);
  problem.plugins.collision = plugins.string("collision", problem.plugins.collision);
  problem.plugins.seed = plugins.string("seed", problem.plugins.seed);
  problem.plugins.solver = plugins.string("solver", problem.plugins.solver);
  problem.plugins.shortener = plugins.string("shortener", problem.plugins.shortener);
}

// A plugin's section kept as text: it is validated once the plugin, and so its declared
// parameters, are known.
PluginSection rawSection(const detail::Fields& section) {
  PluginSection raw;
  for (const std::string& key : section.keys()) {
    YAML::Emitter text;
    text << YAML::Flow << section.node(key);
    raw[key] = {text.c_str(), section.where(key), section.whereKey(key)};
  }
  return raw;
}

void readSeedPlanner(const detail::Fields& doc, Problem& problem) {
  if (!doc.has("seed_planner")) return;
  const detail::Fields section = doc.map("seed_planner");
  for (const std::string& key : section.keys()) {
    if (key == "rng_seed") {
      const long long seed = section.integer("rng_seed", 1);
      if (seed < 0) section.fail(key, "must be a non-negative integer");
      problem.rng_seed = static_cast<std::uint64_t>(seed);
    } else if (key == "time_limit") {
      problem.time_limit = section.number(key);
      if (!(problem.time_limit > 0.0)) section.fail(key, "must be a positive number of seconds");
    } else {
      problem.seed_planner_sections[key] = rawSection(section.map(key));
    }
  }
}

/** A section of plugin sections (bvp_solver, path_shortener, collision_backend): one map per plugin name. */
void readPluginSections(const detail::Fields& doc, const char* group,
                        std::map<std::string, PluginSection>& out) {
  if (!doc.has(group)) return;
  const detail::Fields section = doc.map(group);
  for (const std::string& key : section.keys()) out[key] = rawSection(section.map(key));
}

void readVariational(const detail::Fields& doc, VariationalOptions& options) {
  if (!doc.has("variational")) return;
  const detail::Fields v = doc.map("variational");
  v.allowOnly({"c1", "c2", "d0", "max_iterations", "tolerance", "weights", "mesh_points", "formulation",
               "potential", "hessian"});
  auto positive = [&v](const char* key, double fallback) {
    const double value = v.number(key, fallback);
    if (!(value > 0.0)) v.fail(key, "must be positive");
    return value;
  };
  if (v.has("c1")) options.c1 = positive("c1", 1.0);
  options.c2 = positive("c2", options.c2);
  if (v.has("d0")) options.d0 = positive("d0", 1.0);
  options.max_iterations = v.integerIn("max_iterations", options.max_iterations, 0, kMaxIterationsLimit);
  options.tolerance = positive("tolerance", options.tolerance);
  if (v.has("weights")) {
    options.weights = v.numbers("weights");
    for (double w : options.weights) {
      if (!(w > 0.0)) v.fail("weights", "every weight must be positive");
    }
  }
  if (v.has("mesh_points")) {
    options.mesh_points = v.integerIn("mesh_points", 0, 0, kMaxMeshPoints);
    if (*options.mesh_points != 0 && *options.mesh_points < 3)
      v.fail("mesh_points", "must be 0 or at least 3");
  }
  const std::string formulation = v.string("formulation", toString(options.formulation));
  if (auto parsed = parseFormulation(formulation)) {
    options.formulation = *parsed;
  } else {
    v.fail("formulation", "must be 'paper' or 'penalty', got '" + formulation + "'");
  }
  const std::string potential = v.string("potential", toString(options.potential));
  if (auto parsed = parsePotential(potential)) {
    options.potential = *parsed;
  } else {
    v.fail("potential", "must be 'paper' or 'smooth', got '" + potential + "'");
  }
  const std::string hessian = v.string("hessian", toString(options.hessian));
  if (auto parsed = parseHessian(hessian)) {
    options.hessian = *parsed;
  } else {
    v.fail("hessian", "must be 'finite_differences' or 'gauss_newton', got '" + hessian + "'");
  }
}

void readMultiStart(const detail::Fields& doc, MultiStartOptions& options) {
  if (!doc.has("multi_start")) return;
  const detail::Fields m = doc.map("multi_start");
  m.allowOnly({"seeds", "threads", "time_budget", "guess_planner"});
  options.seeds = m.integerIn("seeds", options.seeds, 1, kMaxMultiStartSeeds);
  options.threads = m.integerIn("threads", options.threads, 0, kMaxMultiStartThreads);
  options.time_budget = m.number("time_budget", options.time_budget);
  if (options.time_budget < 0.0) m.fail("time_budget", "must be >= 0");
  options.guess_planner = m.string("guess_planner", options.guess_planner);
}

/** Fails at `key` unless the file it names is a regular file varplan may read. */
void requireInputFile(const detail::Fields& doc, const std::string& key, const fs::path& file,
                      const std::string& noun) {
  std::error_code error;  // no throwing overload: a name too long is an input error, not a crash
  if (!fs::exists(file, error) && !error) doc.fail(key, noun + " not found: " + file.string());
  try {
    detail::requireRegularFile(file, detail::kMaxInputFileBytes, noun);
  } catch (const InputError& error) {
    doc.fail(key, file.string() + " " + error.message());
  }
}

/** A map given where a file is expected (problems built in code): the document as YAML text. */
std::string inlineDocument(const detail::Fields& doc, const std::string& key) {
  YAML::Emitter out;
  out << doc.node(key);
  return out.c_str();
}

void readRobotOptions(const detail::Fields& doc, const fs::path& folder, Problem& problem) {
  if (doc.has("robot") && doc.node("robot").IsMap()) {  // the robot document itself (a planar chain)
    problem.robot.file = doc.where("robot") + " (robot)";
    problem.robot.text = inlineDocument(doc, "robot");
  } else {
    problem.robot.file = relativeTo(folder, doc.string("robot"));
    requireInputFile(doc, "robot", problem.robot.file, "robot file");
  }
  if (doc.has("srdf")) {
    problem.robot.srdf = relativeTo(folder, doc.string("srdf"));
    requireInputFile(doc, "srdf", problem.robot.srdf, "SRDF file");
  }
  if (doc.has("tip_link")) {
    const YAML::Node tip = doc.node("tip_link");
    if (tip.IsScalar()) {
      problem.robot.tip_links.push_back(tip.Scalar());
    } else if (tip.IsSequence()) {
      for (const auto& item : tip) {
        if (!item.IsScalar()) doc.fail("tip_link", "expected a link name or a list of names");
        problem.robot.tip_links.push_back(item.Scalar());
      }
    } else {
      doc.fail("tip_link", "expected a link name or a list of names");
    }
  }
  if (doc.has("allowed_collisions")) {
    const YAML::Node pairs = doc.node("allowed_collisions");
    if (!pairs.IsSequence()) doc.fail("allowed_collisions", "expected a list of [linkA, linkB] pairs");
    for (const auto& pair : pairs) {
      if (!pair.IsSequence() || pair.size() != 2 || !pair[0].IsScalar() || !pair[1].IsScalar()) {
        doc.fail("allowed_collisions", "expected a list of [linkA, linkB] pairs");
      }
      problem.robot.allowed_collisions.emplace_back(pair[0].Scalar(), pair[1].Scalar());
    }
  }
}

/** `goal` (joint values) or `goal_pose` (a link's pose), exactly one of them. */
void readGoal(const detail::Fields& doc, Problem& problem) {
  if (!doc.has("goal_pose")) {
    problem.goal = doc.numbers("goal");
    return;
  }
  if (doc.has("goal")) doc.fail("goal_pose", "give either `goal` or `goal_pose`, not both");
  problem.goal_pose = detail::readGoalPose(doc);
}

/** angle_unit, start, goal (or goal_pose) and padding. */
void readEnds(const detail::Fields& doc, Problem& problem) {
  const std::string unit = doc.string("angle_unit", "deg");
  if (unit != "deg" && unit != "rad") doc.fail("angle_unit", "must be 'deg' or 'rad', got '" + unit + "'");
  problem.angle_unit = unit == "deg" ? AngleUnit::Degrees : AngleUnit::Radians;
  problem.start = doc.numbers("start");
  readGoal(doc, problem);
  problem.padding = doc.number("padding", 0.0);
  if (problem.padding < 0.0) doc.fail("padding", "must be >= 0");
}

/** The contract's top-level keys and varplan's additions (docs/problem-format.md). */
void allowTopLevelKeys(const detail::Fields& doc) {
  doc.allowOnly({"format_version",
                 "robot",
                 "world",
                 "angle_unit",
                 "start",
                 "goal",
                 "padding",
                 "srdf",
                 "tip_link",
                 "allowed_collisions",
                 "pipeline",
                 "clearance",
                 "plugins",
                 "seed_planner",
                 "bvp_solver",
                 "path_shortener",
                 "collision_backend",
                 "variational",
                 "multi_start",
                 "goal_pose",
                 "trajectory"});
}

/** Where each key of a section was read, for errors found after loading. */
void recordLocations(const detail::Fields& doc, const char* section, Problem& problem) {
  if (!doc.has(section)) return;
  const detail::Fields fields = doc.map(section);
  for (const std::string& key : fields.keys()) problem.key_locations[fields.path(key)] = fields.where(key);
}

}  // namespace

std::pair<std::string, YAML::Node> parseOverride(const std::string& argument) {
  const std::string where = "--set " + argument;
  const auto equals = argument.find('=');
  if (equals == std::string::npos) throw InputError(where, "expected section.key=value");
  const std::string path = argument.substr(0, equals);
  if (path.empty() || path.front() == '.' || path.back() == '.' || path.find("..") != std::string::npos) {
    throw InputError(where, "'" + path + "' is not a dotted key path");
  }
  try {
    return {path, detail::loadYamlText(detail::checkedText(argument.substr(equals + 1), where), where)};
  } catch (const InputError& error) {
    throw InputError(where, "the value: " + error.message());
  }
}

std::string Problem::where(const std::string& dotted_path) const {
  auto it = key_locations.find(dotted_path);
  return it == key_locations.end() ? file.string() : it->second;
}

namespace {

/** The problem a parsed document describes; `name` names it in errors, relative paths are
 *  taken from `folder`. */
Problem problemFromYaml(YAML::Node root, const fs::path& folder, const std::string& name,
                        const std::vector<std::string>& overrides) {
  Problem problem;
  problem.folder = folder;
  SourceLocator locator(name);
  if (!root.IsMap()) throw InputError(name, "a problem file must be a map of keys");
  for (const std::string& argument : overrides) {
    applyOverride(root, argument);
    locator.addOverride(parseOverride(argument).first, argument);
  }
  const detail::Fields doc(root, "", locator);
  allowTopLevelKeys(doc);
  const long long version = doc.integer("format_version", kFormatVersion);  // compared before any cast
  if (version != kFormatVersion) {
    doc.fail("format_version", "unsupported version " + std::to_string(version) +
                                   " (this varplan reads version " + std::to_string(kFormatVersion) + ")");
  }
  readRobotOptions(doc, folder, problem);
  if (doc.has("world") && doc.node("world").IsMap()) {  // the world document itself
    problem.world = worldFromYaml(doc.node("world"), folder, doc.where("world") + " (world)");
  } else {
    problem.world_file = relativeTo(folder, doc.string("world"));
    requireInputFile(doc, "world", problem.world_file, "world file");
    problem.world = loadWorld(problem.world_file);
  }

  readEnds(doc, problem);

  for (const char* key : {"robot", "world", "start"}) problem.key_locations[key] = doc.where(key);
  for (const char* key : {"pipeline", "clearance", "goal", "goal_pose", "trajectory"}) {
    if (doc.has(key)) problem.key_locations[key] = doc.where(key);
  }
  if (doc.has("plugins")) {
    const detail::Fields plugins = doc.map("plugins");
    for (const char* key : {"robot", "collision", "seed", "solver", "shortener"}) {
      problem.key_locations[plugins.path(key)] = plugins.has(key) ? plugins.where(key) : doc.where("plugins");
    }
  }
  readPipeline(doc, problem);
  readPlugins(doc, problem);
  readSeedPlanner(doc, problem);
  readPluginSections(doc, "bvp_solver", problem.bvp_solver_sections);
  readPluginSections(doc, "path_shortener", problem.path_shortener_sections);
  readPluginSections(doc, "collision_backend", problem.collision_backend_sections);
  readVariational(doc, problem.variational);
  readMultiStart(doc, problem.multi_start);
  if (doc.has("trajectory")) detail::readTrajectory(doc, problem.trajectory);
  for (const char* section : {"variational", "goal_pose", "trajectory"})
    recordLocations(doc, section, problem);
  return problem;
}

}  // namespace

Problem loadProblem(const fs::path& file, const std::vector<std::string>& overrides) {
  Problem problem = problemFromYaml(detail::loadYamlFile(file), file.parent_path(), file.string(), overrides);
  problem.file = file;
  return problem;
}

Problem loadProblemText(const std::string& text, const fs::path& folder, const std::string& name,
                        const std::vector<std::string>& overrides) {
  return problemFromYaml(detail::loadYamlText(detail::checkedText(text, name), name), folder, name,
                         overrides);
}

}  // namespace varplan
