#pragma once
/** \file
 * \brief MoveIt PlanningScene + MotionPlanRequest (as MotionBenchMaker stores them) to
 *  a varplan problem file and its spatial world file.
 */
#include <filesystem>
#include <string>
#include <vector>

#include "varplan/plugin/robot_model.h"

namespace varplan {

struct MoveItImportRequest {
  std::filesystem::path scene;
  std::filesystem::path request;
  std::filesystem::path robot;   ///< the URDF the problem will name
  std::filesystem::path srdf;    ///< optional
  std::filesystem::path output;  ///< PROBLEM.yaml; the world goes to PROBLEM.world.yaml beside it
};

struct MoveItImport {
  std::string problem_yaml;
  std::string world_yaml;
  std::filesystem::path world_file;
  int objects = 0;
  int allowed_pairs = 0;
};

/** \brief Converts the pair. Object poses are composed as pose * primitive_pose,
 *  quaternions read [x, y, z, w]; boxes keep full sizes, cylinders [height, radius];
 *  allowed pairs of the scene's collision matrix become allowed_collisions; start and
 *  goal are matched to the robot's joints by name (extra joints ignored, a missing one
 *  an error). Throws InputError naming the file and line. */
MoveItImport importMoveIt(const MoveItImportRequest& request, const RobotModel& robot);

}  // namespace varplan
