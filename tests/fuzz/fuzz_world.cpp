// Fuzzes the world file reader (planar polygons and spatial objects).
#include "fuzz_support.h"
#include "varplan/pipeline/problem.h"
#include "varplan/plugin/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace varplan;
  const auto file = fuzz::writeFile("world.yaml", fuzz::textOf(data, size));
  try {
    loadWorld(file);
  } catch (const InputError&) {
  }
  return 0;
}
