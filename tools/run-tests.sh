#!/usr/bin/env bash
# Installs the dependencies (as root), checks formatting, builds with warnings as
# errors and runs the whole test suite; then does the same under AddressSanitizer
# and UndefinedBehaviorSanitizer, then the tests that run threads under ThreadSanitizer, then
# builds the libFuzzer targets with clang-16 and runs each briefly. Build trees:
# build/release, build/sanitize, build/tsan, build/fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${VARPLAN_JOBS:-2}

bash tools/install-deps.sh

echo "== clang-format check"
git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run -Werror

test_prefix=()  # a command the tests run under (setarch, for ThreadSanitizer)
run_suite() {
  local dir=$1
  shift
  echo "== configure $dir ($*)"
  cmake -S . -B "$dir" -DVARPLAN_WERROR=ON "$@" > "$dir.configure.log" \
    || { cat "$dir.configure.log"; return 1; }
  echo "== build $dir"
  cmake --build "$dir" -j"$jobs"
  echo "== test $dir"
  "${test_prefix[@]}" ctest --test-dir "$dir" -j"$jobs" --output-on-failure
}

mkdir -p build
run_suite build/release -DCMAKE_BUILD_TYPE=Release -DVARPLAN_BUILD_BENCHMARKS=ON
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp \
  run_suite build/sanitize -DVARPLAN_SANITIZE=ON -DVARPLAN_BUILD_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"
# ThreadSanitizer: multi-start's pool, the registry's lazy loading, the bench's watchdog
# (tests/CMakeLists.txt builds only those when VARPLAN_SANITIZE_THREAD is on). GCC 12's TSan
# cannot map its shadow memory under the high ASLR entropy of newer kernels: run it with
# address randomisation off where the machine lets us. The first race stops the process.
if setarch "$(uname -m)" -R true 2> /dev/null; then test_prefix=(setarch "$(uname -m)" -R); fi
TSAN_OPTIONS=halt_on_error=1 run_suite build/tsan -DVARPLAN_SANITIZE_THREAD=ON -DVARPLAN_BUILD_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"
test_prefix=()
# The fuzz targets (tests/fuzz): each replays its corpus, then fuzzes for a few seconds.
CC=clang-16 CXX=clang++-16 run_suite build/fuzz -DVARPLAN_BUILD_FUZZERS=ON -DVARPLAN_BUILD_TESTS=OFF \
  -DVARPLAN_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"
echo "== all tests passed (release, address and thread sanitizers, fuzz targets)"
