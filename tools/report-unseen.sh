#!/usr/bin/env bash
# The default pipeline against ompl:RRTConnect+simplifyMax on MotionBenchMaker problems nobody
# staged (docs/benchmarks.md, "Problems nobody staged"): tools/import-unseen-mbm.sh's seeded draw
# (seed 2026, 3 problems of each of the 7 scene kinds, Panda and UR5), one `varplan bench` run
# (1 seed, the defaults: bullet), every path audited by fcl on the meshes' true triangles, then
# tools/report-tables.sh's tables. Needs the archives of
# ../shared/data/problems/mbm_vamp; without them it says so and exits 0.
# Usage: bash tools/report-unseen.sh [OUT] (build/unseen)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/unseen}
varplan=build/release/bin/varplan
mapfile -t problems < <(bash tools/import-unseen-mbm.sh "$out" 2026 3 panda ur5)
if [ ${#problems[@]} -eq 0 ]; then echo "report-unseen: no problems imported; nothing to report" >&2; exit 0; fi
$varplan bench "${problems[@]}" --seeds 1 --quiet --pipelines default,ompl:RRTConnect+simplifyMax \
  --audit-backend fcl --set collision_backend.fcl.mesh_model=triangles \
  --rows "$out/rows.jsonl" --summary "$out/summary.md" > /dev/null
for robot in panda ur5; do
  grep "_${robot}_" "$out/rows.jsonl" > "$out/${robot}_rows.jsonl" || true
  bash tools/report-tables.sh "$out/${robot}_rows.jsonl" \
    "MotionBenchMaker $robot (unseen: seed 2026, 3 a scene kind), audited by fcl on the triangles" --backend bullet
done
