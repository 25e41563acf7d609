#!/usr/bin/env bash
# run_fuzzer.sh TARGET CORPUS OUT RUNS: replays CORPUS (read-only), then fuzzes RUNS inputs from
# a fixed seed, so a CI run is repeatable; new inputs go to OUT/new, a crashing input to OUT/
# (named by libFuzzer). Exit 0 only if nothing crashed, leaked, hung (10 s per input) or
# allocated beyond 2 GiB.
set -euo pipefail
target=$1 corpus=$2 out=$3 runs=$4
rm -rf "$out" && mkdir -p "$out/new"
exec "$target" -seed=1 -runs="$runs" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
  -artifact_prefix="$out/" -print_final_stats=1 "$out/new" "$corpus"
