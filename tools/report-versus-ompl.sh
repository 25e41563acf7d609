#!/usr/bin/env bash
# The report of docs/benchmarks.md ("The default pipeline against OMPL + simplifier"): one
# `varplan bench` run of the default pipeline and ompl:RRTConnect+simplifyMax (1 seed, the
# defaults, every path audited) on the report half of the generated planar set
# (p060-p119) and on every staged MotionBenchMaker Panda and UR5 problem (bullet), then
# tools/report-tables.sh's tables. Usage: bash tools/report-versus-ompl.sh [OUT] (build/report)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/report}
varplan=build/release/bin/varplan
mkdir -p "$out/mbm"
planar=()
for i in $(seq 60 119); do planar+=("problems/benchmark/planar/problems/p$(printf %03d "$i").yaml"); done
mapfile -t spatial < <(bash tools/import-staged-mbm.sh "$out" panda ur5)
pipelines=default,ompl:RRTConnect+simplifyMax
$varplan bench "${planar[@]}" --seeds 1 --quiet --pipelines $pipelines \
  --rows "$out/planar_rows.jsonl" --summary "$out/planar_summary.md" > /dev/null
$varplan bench "${spatial[@]}" --seeds 1 --quiet --backend bullet --pipelines $pipelines \
  --rows "$out/mbm_rows.jsonl" --summary "$out/mbm_summary.md" > /dev/null
bash tools/report-tables.sh "$out/planar_rows.jsonl" "Planar, report half (p060-p119)"
for robot in panda ur5; do
  grep "_${robot}_" "$out/mbm_rows.jsonl" > "$out/${robot}_rows.jsonl" || true
  bash tools/report-tables.sh "$out/${robot}_rows.jsonl" "MotionBenchMaker $robot (staged problems, bullet)" --backend bullet
done
