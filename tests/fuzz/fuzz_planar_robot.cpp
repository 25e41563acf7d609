// Fuzzes the planar chain robot file reader.
#include "fuzz_support.h"
#include "planar_chain_model.h"
#include "varplan/plugin/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace varplan;
  RobotSource source;
  source.file = "fuzzed_robot.yaml";
  source.text = fuzz::textOf(data, size);
  if (source.text.empty()) return 0;  // empty text means "read the file"
  try {
    planar_chain::loadPlanarChain(source);
  } catch (const InputError&) {
  }
  return 0;
}
