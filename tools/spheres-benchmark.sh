#!/usr/bin/env bash
# The report of docs/spheres.md: every staged MotionBenchMaker Panda and UR5 problem, one
# `varplan bench` run (1 seed, the defaults) of the default pipeline with spheres and with
# bullet, and ompl:RRTConnect+simplifyMax with spheres, every path audited by fcl on the true
# meshes (mesh_model: triangles, set for every run: only the audit and default+fcl use fcl, and
# default+fcl names fcl's default, the hulls, again); then, in a second run, the default pipeline with fcl and with spheres on the first
# Panda problem of each kind (fcl's mesh queries make a run take a minute: all 56 would take
# hours here). Usage: bash tools/spheres-benchmark.sh [OUT] (build/spheres-report)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/spheres-report}
varplan=build/release/bin/varplan
mapfile -t problems < <(bash tools/import-staged-mbm.sh "$out" panda ur5)
firsts=()
for problem in "${problems[@]}"; do
  case $problem in *_panda_0001.yaml) firsts+=("$problem") ;; esac
done
omplmax="plugins.seed=ompl;seed_planner.ompl.planner=RRTConnect;seed_planner.ompl.simplify=max"
omplmax="$omplmax;plugins.solver=none;plugins.shortener=none"
# Sphere covers are generated once (and cached) before the timed runs.
$varplan check "${problems[0]}" --set plugins.collision=spheres > /dev/null || true
$varplan check "$(ls "$out"/mbm/*_ur5_0001.yaml | head -1)" --set plugins.collision=spheres > /dev/null || true
exact="collision_backend.fcl.mesh_model=triangles"
$varplan bench "${problems[@]}" --seeds 1 --quiet --audit-backend fcl --set "$exact" \
  --pipeline "default+spheres=plugins.collision=spheres" --pipeline "default+bullet=plugins.collision=bullet" \
  --pipeline "ompl:RRTConnect+simplifyMax+spheres=$omplmax;plugins.collision=spheres" \
  --rows "$out/rows.jsonl" --summary "$out/summary.md" > /dev/null
$varplan bench "${firsts[@]}" --seeds 1 --quiet --audit-backend fcl --set "$exact" \
  --pipeline "default+spheres=plugins.collision=spheres" \
  --pipeline "default+fcl=plugins.collision=fcl;collision_backend.fcl.mesh_model=convex_hull" \
  --rows "$out/fcl_rows.jsonl" --summary "$out/fcl_summary.md" > /dev/null
for robot in panda ur5; do
  echo "## MotionBenchMaker $robot (staged problems), audited by fcl"
  grep "_${robot}_" "$out/rows.jsonl" > "$out/${robot}_rows.jsonl" || true
  /usr/bin/python3 tools/spheres-report.py "$out/${robot}_rows.jsonl"
  echo
done
echo "## Panda, first problem of each kind: fcl against spheres"
/usr/bin/python3 tools/spheres-report.py "$out/fcl_rows.jsonl"
