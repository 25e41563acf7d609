#!/usr/bin/env bash
# The report of docs/benchmarks.md ("The default pipeline against OMPL + simplifier"): one
# `varplan bench` run of the default pipeline and ompl:RRTConnect+simplifyMax (1 seed, the
# defaults, every path audited) on the report half of the generated planar set
# (p060-p119) and on every staged MotionBenchMaker Panda and UR5 problem (bullet), then
# tools/versus-ompl.py's and tools/clearance-report.py's tables. Usage: bash tools/report-versus-ompl.sh [OUT] (build/report)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/report}
varplan=build/release/bin/varplan
mkdir -p "$out/mbm"
planar=()
for i in $(seq 60 119); do planar+=("problems/benchmark/planar/problems/p$(printf %03d "$i").yaml"); done
spatial=()
for robot in panda ur5; do
  urdf=robots/panda/panda.urdf srdf=robots/panda/panda.srdf
  if [ "$robot" = ur5 ]; then urdf=robots/ur5_robotiq85/ur5.urdf srdf=robots/ur5_robotiq85/ur5.srdf; fi
  for dir in problems/mbm/$robot/*/; do
    for scene in "$dir"scene*.yaml; do
      n=$(basename "$scene" .yaml); n=${n#scene}
      problem="$out/mbm/$(basename "$dir")_$n.yaml"
      if $varplan import-moveit "$scene" "${dir}request$n.yaml" --robot "$urdf" --srdf "$srdf" -o "$problem" \
        > /dev/null 2> "$problem.import.txt"; then spatial+=("$problem"); fi
    done
  done
done
pipelines=default,ompl:RRTConnect+simplifyMax
$varplan bench "${planar[@]}" --seeds 1 --quiet --pipelines $pipelines \
  --rows "$out/planar_rows.jsonl" --summary "$out/planar_summary.md" > /dev/null
$varplan bench "${spatial[@]}" --seeds 1 --quiet --backend bullet --pipelines $pipelines \
  --rows "$out/mbm_rows.jsonl" --summary "$out/mbm_summary.md" > /dev/null
echo "## Planar, report half (p060-p119)"
/usr/bin/python3 tools/versus-ompl.py --from-rows "$out/planar_rows.jsonl" --absolute
echo; echo "Clearance kept where free space allows (least distance over min(target, start, goal clearance))"; echo
/usr/bin/python3 tools/clearance-report.py "$out/planar_rows.jsonl"
for robot in panda ur5; do
  grep "_${robot}_" "$out/mbm_rows.jsonl" > "$out/${robot}_rows.jsonl" || true
  echo; echo "## MotionBenchMaker $robot (staged problems, bullet)"
  /usr/bin/python3 tools/versus-ompl.py --from-rows "$out/${robot}_rows.jsonl" --absolute
  echo; echo "Clearance kept where free space allows"; echo
  /usr/bin/python3 tools/clearance-report.py "$out/${robot}_rows.jsonl" --backend bullet
done
