#!/usr/bin/env bash
# Plans a spatial problem with one backend and re-checks the returned path with another
# (`varplan check --path`: certified and sampled every 0.002 rad, joint limits, exact
# start and goal). An fcl check is on the meshes' triangles (mesh_model: triangles, exact), not
# on the hulls fcl plans with by default. Usage:
# spatial_end_to_end.sh VARPLAN PROBLEM PLAN_BACKEND CHECK_BACKEND [--set ...]
set -euo pipefail
varplan=$1 problem=$2 planner=$3 checker=$4
shift 4
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$varplan" plan "$problem" --quiet --json "$out/result.json" --set "plugins.collision=$planner" "$@"
grep -q '"status": "success"' "$out/result.json"
exact=()
if [ "$checker" = fcl ]; then exact=(--set collision_backend.fcl.mesh_model=triangles); fi
"$varplan" check "$problem" --path "$out/result.json" --set "plugins.collision=$checker" "${exact[@]}"
