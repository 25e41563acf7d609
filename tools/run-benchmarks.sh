#!/usr/bin/env bash
# Reproduces every benchmark number of docs/benchmarks.md from a fresh build:
#   bash tools/run-benchmarks.sh [OUT]        (default OUT: build/bench)
# 1. varplan bench on the bundled planar problems (5 seeds; the paper's pipeline, OMPL alone
#    and OMPL-seeded, RRT* for 5 s, the straight line with the smooth penalty), planar_polygon;
# 2. varplan bench on MotionBenchMaker Panda problems (2 of each scene kind, 1 seed), bullet;
# 3. the relaxation Google Benchmark versus DOF and mesh points (the scaling study);
# 4. the plots (tools/plot-bench.py, matplotlib).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/bench}
mkdir -p "$out"
if [ "$(id -u)" -eq 0 ]; then bash tools/install-deps.sh --figures; fi
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j2 > /dev/null
varplan=build/release/bin/varplan

$varplan bench problems/planar/*.yaml --seeds 5 --time-limit 5 --quiet \
  --pipelines sbl+variational,ompl:RRTConnect+simplifyMax,ompl:SBL+simplifyMax,ompl:RRTConnect+variational,ompl:RRTstar,straight+smooth \
  --rows "$out/planar_rows.jsonl" --summary "$out/planar_summary.md" > /dev/null

mkdir -p "$out/mbm"
problems=()
for kind in bookshelf_small bookshelf_tall bookshelf_thin box cage table_pick table_under_pick; do
  for n in 0001 0002; do
    dir=problems/mbm/panda/${kind}_panda
    $varplan import-moveit "$dir/scene$n.yaml" "$dir/request$n.yaml" --robot "robots/panda/panda.urdf" \
      --srdf "robots/panda/panda.srdf" -o "$out/mbm/${kind}_$n.yaml" > /dev/null
    problems+=("$out/mbm/${kind}_$n.yaml")
  done
done
$varplan bench "${problems[@]}" --seeds 1 --backend bullet --time-limit 30 --quiet \
  --pipelines sbl+variational,ompl:RRTConnect+simplifyMax,ompl:RRTConnect+variational,straight+smooth \
  --set variational.mesh_points=100 --set bvp_solver.kinsol.time_limit=60 \
  --rows "$out/mbm_rows.jsonl" --summary "$out/mbm_summary.md" > /dev/null

# Scaling in a cluttered world: chains of 2 to 32 joints (problems/scaling, OMPL seeds: SBL's
# faithful connection rule fails beyond 16 joints), and 25 to 800 mesh points on the six-link case.
$varplan bench problems/scaling/chain_*.yaml --seeds 1 --time-limit 60 --quiet \
  --pipelines ompl:RRTConnect+variational --rows "$out/scaling_dof_rows.jsonl" > /dev/null
mesh=()
for m in 25 50 100 200 400 800; do mesh+=(--pipeline "mesh$m=plugins.seed=sbl;variational.mesh_points=$m"); done
$varplan bench problems/planar/six_link_five_obstacles.yaml --seeds 1 --quiet --pipelines "" "${mesh[@]}" \
  --rows "$out/scaling_mesh_rows.jsonl" > /dev/null

build/release/bin/relaxation_benchmark --benchmark_filter='OneIteration/kinsol|FullOptimization/kinsol' \
  --benchmark_out="$out/relaxation.json" --benchmark_out_format=json > "$out/relaxation.txt"

/usr/bin/python3 tools/plot-bench.py --rows "$out/planar_rows.jsonl" --scaling "$out/relaxation.json" \
  --scaling-rows "$out/scaling_dof_rows.jsonl" --scaling-rows "$out/scaling_mesh_rows.jsonl" --out "$out/figures" \
  | tee "$out/scaling_fits.txt"
echo "benchmark results in $out"
