// Fuzzes the result JSON reader of `varplan check --path`.
#include "fuzz_support.h"
#include "varplan/path_audit.h"
#include "varplan/plugin/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace varplan;
  const auto file = fuzz::writeFile("result.json", fuzz::textOf(data, size));
  try {
    cli::readResultPath(file.string(), "--path");
  } catch (const InputError&) {
  }
  return 0;
}
