// Fuzzes the MoveIt scene and request import: the scene, a line "----", the request.
#include "fuzz_support.h"
#include "urdf_model.h"
#include "varplan/moveit_import.h"
#include "varplan/plugin/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace varplan;
  static const std::unique_ptr<RobotModel> robot = [] {
    RobotSource source;
    source.file = fuzz::writeFile("arm.urdf", fuzz::kTwoLinkUrdf);
    return varplan::urdf::loadUrdf(source);
  }();
  const auto [scene, request] = fuzz::splitTwo(fuzz::textOf(data, size));
  MoveItImportRequest files;
  files.scene = fuzz::writeFile("scene.yaml", scene);
  files.request = fuzz::writeFile("request.yaml", request);
  files.robot = fuzz::scratch() / "arm.urdf";
  files.output = fuzz::scratch() / "problem.yaml";
  try {
    importMoveIt(files, *robot);
  } catch (const InputError&) {
  }
  return 0;
}
