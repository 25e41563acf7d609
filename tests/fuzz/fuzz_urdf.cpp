// Fuzzes the URDF reader and, after a line "----", the SRDF reader.
#include "fuzz_support.h"
#include "urdf_model.h"
#include "varplan/plugin/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace varplan;
  const auto [urdf, srdf] = fuzz::splitTwo(fuzz::textOf(data, size));
  RobotSource source;
  source.file = fuzz::scratch() / "robot.urdf";
  source.text = urdf;
  if (source.text.empty()) return 0;  // empty text means "read the file"
  if (!srdf.empty()) source.srdf = fuzz::writeFile("robot.srdf", srdf);
  try {
    varplan::urdf::loadUrdf(source);
  } catch (const InputError&) {
  }
  return 0;
}
