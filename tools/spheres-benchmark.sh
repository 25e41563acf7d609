#!/usr/bin/env bash
# The report of docs/spheres.md: every staged MotionBenchMaker Panda and UR5 problem, one
# `varplan bench` run a robot (1 seed, the defaults) of issue 14's four pipelines: the default
# pipeline with spheres, with bullet and with fcl (its default model, the meshes' hulls), and
# ompl:RRTConnect+simplifyMax with spheres; every path audited by fcl (the bench's dense check
# of the returned path):
# - Panda: on the true meshes (mesh_model: triangles, set for the whole run, so default+fcl
#   names the hulls again for its planning);
# - UR5: on the meshes' hulls (a triangle audit of a UR5 path takes minutes: its gripper meshes
#   have 78,000 and 115,000 vertices). A hull holds its mesh, so a path free for the hulls is
#   free for the meshes; default+fcl is then audited on the model it planned on.
# Usage: bash tools/spheres-benchmark.sh [OUT] (build/spheres-report)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/spheres-report}
varplan=build/release/bin/varplan
mapfile -t panda < <(bash tools/import-staged-mbm.sh "$out" panda)
mapfile -t ur5 < <(bash tools/import-staged-mbm.sh "$out" ur5)
omplmax="plugins.seed=ompl;seed_planner.ompl.planner=RRTConnect;seed_planner.ompl.simplify=max"
omplmax="$omplmax;plugins.solver=none;plugins.shortener=none"
# Sphere covers are generated once (and cached) before the timed runs.
$varplan check "${panda[0]}" --set plugins.collision=spheres > /dev/null || true
$varplan check "${ur5[0]}" --set plugins.collision=spheres > /dev/null || true
pipelines=(--pipeline "default+spheres=plugins.collision=spheres" --pipeline "default+bullet=plugins.collision=bullet"
  --pipeline "default+fcl=plugins.collision=fcl;collision_backend.fcl.mesh_model=convex_hull"
  --pipeline "ompl:RRTConnect+simplifyMax+spheres=$omplmax;plugins.collision=spheres")
$varplan bench "${panda[@]}" --seeds 1 --quiet --audit-backend fcl --set collision_backend.fcl.mesh_model=triangles \
  "${pipelines[@]}" --rows "$out/panda_rows.jsonl" --summary "$out/panda_summary.md" > /dev/null
$varplan bench "${ur5[@]}" --seeds 1 --quiet --audit-backend fcl --set collision_backend.fcl.mesh_model=convex_hull \
  "${pipelines[@]}" --rows "$out/ur5_rows.jsonl" --summary "$out/ur5_summary.md" > /dev/null
echo "## MotionBenchMaker Panda (staged problems), audited by fcl on the meshes' triangles"
/usr/bin/python3 tools/spheres-report.py "$out/panda_rows.jsonl"
echo
echo "## MotionBenchMaker UR5 (staged problems), audited by fcl on the meshes' hulls"
/usr/bin/python3 tools/spheres-report.py "$out/ur5_rows.jsonl"
