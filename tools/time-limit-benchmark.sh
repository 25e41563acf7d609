#!/usr/bin/env bash
# How well seed_planner.time_limit holds: MotionBenchMaker UR5 and Panda problems that no seed
# planner solves within the limit, fcl (the slowest backend), one varplan bench run; prints
# seed_s / time_limit over the runs the limit ended (docs/benchmarks.md, "Time limits").
# Usage: tools/time-limit-benchmark.sh [TIME_LIMIT=0.5] [SEEDS=3]
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-0.5}
seeds=${2:-3}
varplan=build/release/bin/varplan
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for robot in ur5:ur5_robotiq85/ur5 panda:panda/panda; do
  name=${robot%%:*} stem=robots/${robot#*:}
  kinds="cage bookshelf_tall box table_pick"
  [ "$name" = panda ] && kinds="cage box"
  for kind in $kinds; do
    dir=problems/mbm/$name/${kind}_$name
    "$varplan" import-moveit "$dir/scene0001.yaml" "$dir/request0001.yaml" --robot "$stem.urdf" \
      --srdf "$stem.srdf" -o "$work/${name}_${kind}.yaml" > /dev/null
  done
done
problems=()
for file in "$work"/*.yaml; do [[ $file == *.world.yaml ]] || problems+=("$file"); done
"$varplan" bench "${problems[@]}" --seeds "$seeds" --backend fcl --audit-backend bullet --time-limit "$limit" \
  --pipelines sbl,ompl:RRTConnect --quiet --rows "$work/rows.jsonl" \
  --pipeline 'rrt_long_edges=plugins.seed=ompl;seed_planner.ompl.planner=RRT;seed_planner.ompl.range=50;plugins.solver=none;plugins.shortener=none' \
  > /dev/null
python3 - "$work/rows.jsonl" "$limit" <<'PY'
import json, statistics, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
limit = float(sys.argv[2])
ended = [r for r in rows if r["seed_status"] in ("time_limit", "approximate")]
ratios = sorted(r["seed_s"] / limit for r in ended)
print(f"{len(rows)} runs, {len(ended)} ended by the {limit:g} s limit; seed_s / limit: median "
      f"{statistics.median(ratios):.3f}, max {ratios[-1]:.3f}, over 1.1: {sum(x > 1.1 for x in ratios)}")
for pipeline in sorted({r["pipeline"] for r in ended}):
    mine = sorted(r["seed_s"] / limit for r in ended if r["pipeline"] == pipeline)
    print(f"  {pipeline}: {len(mine)} runs, median {statistics.median(mine):.3f}, max {mine[-1]:.3f}")
PY
