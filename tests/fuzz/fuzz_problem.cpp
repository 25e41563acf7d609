// Fuzzes the problem YAML loader (robot and world fixed beside it).
#include "fuzz_support.h"
#include "varplan/pipeline/problem.h"
#include "varplan/plugin/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace varplan;
  static const bool ready = [] {
    fuzz::writeFile("two_link.yaml", fuzz::kTwoLinkRobot);
    fuzz::writeFile("one_box.yaml", fuzz::kOneBoxWorld);
    return true;
  }();
  (void)ready;
  const auto file = fuzz::writeFile("problem.yaml", fuzz::textOf(data, size));
  try {
    loadProblem(file, {});
  } catch (const InputError&) {
  }
  return 0;
}
