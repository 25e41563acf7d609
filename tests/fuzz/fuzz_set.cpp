// Fuzzes the --set parser and its application to a valid problem.
#include "fuzz_support.h"
#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/pipeline/problem.h"
#include "varplan/plugin/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace varplan;
  static const std::filesystem::path problem = [] {
    fuzz::writeFile("two_link.yaml", fuzz::kTwoLinkRobot);
    fuzz::writeFile("one_box.yaml", fuzz::kOneBoxWorld);
    return fuzz::writeFile("problem.yaml", fuzz::kGoodProblem);
  }();
  const std::string argument = fuzz::textOf(data, size);
  try {
    parseOverride(argument);
    loadProblem(problem, {argument});
  } catch (const InputError&) {
  }
  return 0;
}
