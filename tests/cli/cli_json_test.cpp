// The CLI end to end, in process: the contract's result JSON and exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "varplan/commands.h"
#include "varplan/pipeline/problem.h"

namespace varplan::cli {
namespace {

struct CliRun {
  int code;
  std::string out;
  std::string err;
};

CliRun runCli(std::vector<std::string> args) {
  args.insert(args.begin(), "varplan");
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  std::ostringstream out, err;
  const int code = run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

const std::string kExample = VARPLAN_PROBLEMS_DIR "/planar/six_link_open_field.yaml";

TEST(CliJson, PlanWritesTheContractFields) {
  const CliRun run_result = runCli({"plan", kExample, "--quiet"});
  ASSERT_EQ(run_result.code, 0) << run_result.err;
  const auto json = nlohmann::json::parse(run_result.out);
  EXPECT_EQ(json["format_version"], 1);
  EXPECT_EQ(json["status"], "success");
  EXPECT_EQ(json["dof"], 6);
  EXPECT_EQ(json["angle_unit"], "deg");
  EXPECT_EQ(json["plugins"]["robot"], "planar_chain");
  // The file names no plugins: the default pipeline.
  EXPECT_EQ(json["plugins"]["seed"], "ompl");
  EXPECT_EQ(json["plugins"]["shortener"], "shortcut");
  EXPECT_EQ(json["plugins"]["solver"], "kinsol");
  EXPECT_EQ(json["parameters"]["pipeline"], "default");
  EXPECT_GT(json["seed"]["min_distance"].get<double>(), 0.0);
  EXPECT_GT(json["seed"]["path_length"].get<double>(), 0.0);
  EXPECT_FALSE(json["optimized"].is_null());
  EXPECT_EQ(json["path"].front(), (std::vector<double>{-20, 10, 10, 10, 10, 10}));
  EXPECT_EQ(json["path"].back(), (std::vector<double>{120, -20, -20, -20, -10, 0}));
  // c1 = 1/2 |goal - start|^2 in radians (the straight segment's kinetic energy), d0 = sqrt(2)
  // clearance, the clearance 2 % of the chain's reach (links 10 + 9 + 8 + 7 + 6 + 5 = 45 plus
  // the last link's half width, as sweepBounds() gives it).
  const double degrees_squared = 140 * 140 + 30 * 30 + 30 * 30 + 30 * 30 + 20 * 20 + 10 * 10;
  EXPECT_NEAR(json["parameters"]["variational.c1"].get<double>(),
              0.5 * degrees_squared * std::pow(std::numbers::pi / 180, 2), 1e-12);
  const double clearance = json["parameters"]["clearance"];
  EXPECT_NEAR(clearance, 0.02 * 45, 0.02 * 2);
  EXPECT_NEAR(json["parameters"]["variational.d0"].get<double>(), std::sqrt(2.0) * clearance, 1e-12);
  EXPECT_EQ(json["clearance"]["target"].get<double>(), clearance);
  EXPECT_GE(json["clearance"]["min_distance"].get<double>(), clearance);  // an open field
  EXPECT_TRUE(json["clearance"]["below"].empty());
}

TEST(CliJson, PlacesBelowTheClearanceAreReportedAndAreNoFailure) {
  // 100 world units is more than any point of the open field clears: one run, every point.
  const CliRun run_result = runCli({"plan", kExample, "--quiet", "--set", "clearance=100"});
  ASSERT_EQ(run_result.code, 0) << run_result.err;
  const auto json = nlohmann::json::parse(run_result.out);
  EXPECT_EQ(json["status"], "success");
  EXPECT_EQ(json["clearance"]["target"], 100.0);
  ASSERT_EQ(json["clearance"]["below"].size(), 1u);
  const auto& run = json["clearance"]["below"][0];
  EXPECT_EQ(run["from_point"], 0);
  EXPECT_EQ(run["to_point"].get<std::size_t>(), json["path"].size() - 1);
  // The run's least point distance is no less than the certified least distance of the path.
  EXPECT_GE(run["min_distance"].get<double>(), json["clearance"]["min_distance"].get<double>() - 1e-9);
  EXPECT_LT(run["min_distance"].get<double>(), 100.0);
}

TEST(CliJson, ThePaperPipelineKeepsThePapersConstants) {
  const CliRun run_result = runCli({"plan", kExample, "--quiet", "--set", "pipeline=paper"});
  ASSERT_EQ(run_result.code, 0) << run_result.err;
  const auto json = nlohmann::json::parse(run_result.out);
  EXPECT_EQ(json["plugins"]["seed"], "sbl");
  EXPECT_EQ(json["plugins"]["shortener"], "none");
  EXPECT_TRUE(json["shortened"].is_null());
  EXPECT_EQ(json["parameters"]["variational.c1"], 1e30);
  EXPECT_EQ(json["parameters"]["variational.d0"], 0.1);
  EXPECT_EQ(json["parameters"]["clearance"], 0.0);
  EXPECT_EQ(json["parameters"]["variational.mesh_points"], 0);
}

TEST(CliJson, TheShortenerStageIsReportedBetweenSeedAndPath) {
  const std::string detour = VARPLAN_PROBLEMS_DIR "/planar/six_link_five_obstacles.yaml";
  const auto plain = nlohmann::json::parse(
      runCli({"plan", detour, "--quiet", "--set", "plugins.solver=none", "--set", "plugins.shortener=none"})
          .out);
  EXPECT_TRUE(plain["shortened"].is_null());     // plugins.shortener: none
  EXPECT_EQ(plain["path"], plain["seed_path"]);  // no shortener, no solver: the seed untouched
  const CliRun shortened =
      runCli({"plan", detour, "--quiet", "--set", "plugins.solver=none", "--set",
              "plugins.shortener=shortcut", "--set", "path_shortener.shortcut.max_failures=50"});
  ASSERT_EQ(shortened.code, 0) << shortened.err;
  const auto json = nlohmann::json::parse(shortened.out);
  EXPECT_EQ(json["plugins"]["shortener"], "shortcut");
  EXPECT_EQ(json["seed_path"], plain["seed_path"]);  // the seed stays the seed planner's raw output
  const double seed = json["seed"]["path_length"], after = json["shortened"]["path_length"];
  EXPECT_LT(after, seed);
  EXPECT_GT(json["shortened"]["min_distance"].get<double>(), 0.0);
  EXPECT_GE(json["shortened"]["time_s"].get<double>(), 0.0);
  EXPECT_EQ(json["path"].front(), json["seed_path"].front());
  EXPECT_EQ(json["path"].back(), json["seed_path"].back());
  EXPECT_EQ(json["parameters"]["path_shortener.shortcut.max_failures"], 50);
}

TEST(CliJson, SameResultInRadians) {
  // The problem in radians gives the same path length in radians.
  const auto deg = nlohmann::json::parse(runCli({"plan", kExample, "--quiet"}).out);
  const double pi = 3.14159265358979323846;
  const CliRun rad =
      runCli({"plan", kExample, "--quiet", "--set", "angle_unit=rad", "--set",
              "start=[" + std::to_string(-20 * pi / 180) + "," + std::to_string(10 * pi / 180) + "," +
                  std::to_string(10 * pi / 180) + "," + std::to_string(10 * pi / 180) + "," +
                  std::to_string(10 * pi / 180) + "," + std::to_string(10 * pi / 180) + "]",
              "--set",
              "goal=[" + std::to_string(120 * pi / 180) + "," + std::to_string(-20 * pi / 180) + "," +
                  std::to_string(-20 * pi / 180) + "," + std::to_string(-20 * pi / 180) + "," +
                  std::to_string(-10 * pi / 180) + ",0]"});
  ASSERT_EQ(rad.code, 0) << rad.err;
  const auto json = nlohmann::json::parse(rad.out);
  EXPECT_NEAR(json["seed"]["path_length"].get<double>() * 180 / pi, deg["seed"]["path_length"].get<double>(),
              1e-3);
}

TEST(CliJson, AngleParametersAreReportedInTheProblemsUnit) {
  // rho is given in angle_unit and reported back in it, not in the radians plugins see.
  const CliRun set =
      runCli({"plan", kExample, "--quiet", "--set", "plugins.seed=sbl", "--set", "seed_planner.sbl.rho=20"});
  ASSERT_EQ(set.code, 0) << set.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(set.out)["parameters"]["seed_planner.sbl.rho"].get<double>(), 20.0);
  const CliRun rad =
      runCli({"plan", kExample, "--quiet", "--set", "plugins.seed=sbl", "--set", "angle_unit=rad", "--set",
              "start=[0,0,0,0,0,0]", "--set", "goal=[0.5,0,0,0,0,0]", "--set", "seed_planner.sbl.rho=0.25"});
  ASSERT_EQ(rad.code, 0) << rad.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(rad.out)["parameters"]["seed_planner.sbl.rho"].get<double>(), 0.25);
}

TEST(CliJson, MaxStepDensifiesThePath) {
  const auto json = nlohmann::json::parse(runCli({"plan", kExample, "--quiet", "--max-step", "1"}).out);
  const auto& path = json["path"];
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_LE(std::abs(path[k][j].get<double>() - path[k - 1][j].get<double>()), 1.0 + 1e-9);
    }
  }
}

TEST(CliJson, InvalidInputIsExitTwoWithTheErrorInTheJson) {
  const CliRun run_result = runCli({"plan", VARPLAN_TEST_DATA_DIR "/bad_input/unknown_key.yaml"});
  EXPECT_EQ(run_result.code, 2);
  const auto json = nlohmann::json::parse(run_result.out);
  EXPECT_EQ(json["status"], "invalid_input");
  EXPECT_NE(json["error"].get<std::string>().find("unknown_key.yaml:5:1"), std::string::npos);
}

TEST(CliJson, NoSeedIsExitOne) {
  // The straight segment through the obstacle: the straight-line planner has no path.
  const CliRun run_result =
      runCli({"plan", VARPLAN_TEST_DATA_DIR "/good/free_move.yaml", "--quiet", "--set", "goal=[90, 0]"});
  EXPECT_EQ(run_result.code, 1);
  EXPECT_EQ(nlohmann::json::parse(run_result.out)["status"], "no_seed");
}

TEST(CliJson, UnknownSubcommandOrOptionIsExitTwo) {
  EXPECT_EQ(runCli({"frobnicate"}).code, 2);
  EXPECT_EQ(runCli({"plan", kExample, "--no-such-option"}).code, 2);
}

TEST(CliJson, SvgShowsObstaclesPathsAndPoses) {
  const std::string svg = ::testing::TempDir() + "/plan.svg";
  const CliRun run_result = runCli({"plan", VARPLAN_PROBLEMS_DIR "/planar/two_link_one_obstacle.yaml",
                                    "--quiet", "--svg", svg, "--json", ::testing::TempDir() + "/plan.json"});
  ASSERT_EQ(run_result.code, 0) << run_result.err;
  std::ifstream file(svg);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<svg", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n') > 10, true);
  EXPECT_NE(text.find("stroke-dasharray"), std::string::npos);  // the seed's end-effector path
  EXPECT_NE(text.find("#1a7f37"), std::string::npos);           // the returned path
  // One obstacle, the bounds and 7 poses of 2 links.
  std::size_t polygons = 0;
  for (std::size_t at = text.find("<polygon"); at != std::string::npos; at = text.find("<polygon", at + 1))
    ++polygons;
  EXPECT_EQ(polygons, 1u + 1u + 7u * 2u);
}

TEST(CliJson, PluginsListsEachPluginWithItsFile) {
  const CliRun run_result = runCli({"plugins"});
  EXPECT_EQ(run_result.code, 0);
  EXPECT_NE(run_result.out.find("varplan_plugin_planar_polygon.so"), std::string::npos);
  EXPECT_NE(run_result.out.find("straight_line"), std::string::npos);
}

TEST(CliJson, TrajectoryTimesThePathFromRestToRestWithinTheLimits) {
  const CliRun run_result = runCli({"plan", kExample, "--quiet", "--trajectory"});
  ASSERT_EQ(run_result.code, 0) << run_result.err;
  const auto json = nlohmann::json::parse(run_result.out);
  const auto& t = json["trajectory"];
  ASSERT_TRUE(t.is_object());
  const std::vector<double> times = t["times"];
  ASSERT_GE(times.size(), 3u);
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_EQ(times.back(), t["duration"].get<double>());
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end(), std::less_equal<>()));
  EXPECT_EQ(t["positions"].front(), json["path"].front());  // exactly start and the path's end
  EXPECT_EQ(t["positions"].back(), json["path"].back());
  EXPECT_EQ(t["positions"].size(), times.size());
  EXPECT_EQ(t["velocities"].size(), times.size());
  EXPECT_EQ(t["accelerations"].size(), times.size());
  // The planar chain gives no velocity limits: 1 rad/s, full speed in 0.5 s, in degrees.
  const std::vector<double> vmax = json["parameters"]["trajectory.max_velocity"];
  EXPECT_NEAR(vmax.at(0), 180.0 / std::numbers::pi, 1e-9);
  for (const auto& velocity : t["velocities"]) {
    for (std::size_t j = 0; j < vmax.size(); ++j)
      EXPECT_LE(std::abs(velocity[j].get<double>()), vmax[j] * (1 + 1e-9));
  }
  EXPECT_GT(t["min_distance"].get<double>(), 0.0);
  // A straight path (the open field's) takes the trapezoid's time; corners only gain.
  EXPECT_LE(t["duration"].get<double>(), t["per_segment_duration"].get<double>() * (1 + 1e-3));
}

TEST(CliJson, AnUnreachablePoseIsNoGoalExitOne) {
  const CliRun run_result =
      runCli({"plan", VARPLAN_SOURCE_DIR "/tests/data/good/seven_dof_pose.yaml", "--quiet", "--set",
              "goal_pose.position=[3, 3, 3]", "--set", "goal_pose.attempts=3"});
  EXPECT_EQ(run_result.code, 1) << run_result.err;
  const auto json = nlohmann::json::parse(run_result.out);
  EXPECT_EQ(json["status"], "no_goal");
  EXPECT_EQ(json["goal_pose"]["attempts"], 3);
  EXPECT_FALSE(json.contains("goal"));
}

TEST(CliJson, GoalPoseWritesAPoseProblemOfTheGoalsPose) {
  const std::string out = ::testing::TempDir() + "/shelf_pose.yaml";
  const std::string source = VARPLAN_PROBLEMS_DIR "/spatial/seven_dof_shelf.yaml";
  const CliRun run_result = runCli({"goal-pose", source, "--link", "hand", "-o", out});
  ASSERT_EQ(run_result.code, 0) << run_result.err;
  const Problem pose = loadProblem(out);  // its file names rewritten relative to the new folder
  ASSERT_TRUE(pose.goal_pose.has_value());
  EXPECT_TRUE(pose.goal.empty());
  EXPECT_EQ(pose.start, loadProblem(source).start);
  // Hand-computed: at the goal (0, 55, 0, 70, 0, -35, 0) deg the hand points along +x at
  // z = 0.44 m (the tests' pose problem), 90 degrees about y.
  EXPECT_NEAR(pose.goal_pose->position.z(), 0.44, 1e-9);
  EXPECT_NEAR(pose.goal_pose->position.y(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(pose.goal_pose->orientation.y()), std::sqrt(0.5), 1e-9);
  const CliRun unknown = runCli({"goal-pose", source, "--link", "gripper"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("no link named 'gripper'"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace varplan::cli
