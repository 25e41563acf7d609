#!/usr/bin/env bash
# The report of docs/spheres.md: every staged MotionBenchMaker Panda and UR5 problem, one
# `varplan bench` run a robot (1 seed, the defaults) of issue 14's four pipelines: the default
# pipeline with spheres, with bullet and with fcl (its default model, the meshes' hulls), and
# ompl:RRTConnect+simplifyMax with spheres; every path audited by fcl on the true meshes
# (mesh_model: triangles, set for the whole run, so default+fcl names fcl's hulls again for
# its planning; the bench's dense check of the returned path). Not on fcl's hulls: a hull
# reaches beyond its mesh (up to 1.5 cm on the UR5's), so a spheres path that is free for the
# meshes can touch a hull (UR5 bookshelf_small 0002: -0.0008 m on the hulls, 0.0059 on the
# triangles).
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
for robot in panda ur5; do
  declare -n problems=$robot
  $varplan bench "${problems[@]}" --seeds 1 --quiet --audit-backend fcl --set collision_backend.fcl.mesh_model=triangles \
    "${pipelines[@]}" --rows "$out/${robot}_rows.jsonl" --summary "$out/${robot}_summary.md" > /dev/null
  echo "## MotionBenchMaker $robot (staged problems), audited by fcl on the meshes' triangles"
  /usr/bin/python3 tools/spheres-report.py "$out/${robot}_rows.jsonl"
  echo
done
