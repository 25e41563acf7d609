#!/usr/bin/env bash
# Problems nobody staged: a seeded draw of PER_KIND MotionBenchMaker problems of every scene kind
# from the full archives in ../shared/data/problems/mbm_vamp/archives (numbers 0006-0100; the
# staged ones are 0001-0005), with no filter on any planner's success, imported into OUT/mbm
# with `varplan import-moveit`; prints the problem files written, one per line (a problem that
# does not import leaves its message in PROBLEM.import.txt). Without the archives it says so
# and exits 0 with nothing written.
# Usage: tools/import-unseen-mbm.sh OUT SEED PER_KIND ROBOT... (panda, ur5)
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1 seed=$2 per_kind=$3
shift 3
archives=../shared/data/problems/mbm_vamp/archives
if [ ! -d "$archives" ]; then
  echo "import-unseen-mbm: no archives at $archives; nothing imported" >&2
  exit 0
fi
varplan=build/release/bin/varplan
mkdir -p "$out/mbm" "$out/archives"
for robot in "$@"; do
  urdf=robots/panda/panda.urdf srdf=robots/panda/panda.srdf
  if [ "$robot" = ur5 ]; then urdf=robots/ur5_robotiq85/ur5.urdf srdf=robots/ur5_robotiq85/ur5.srdf; fi
  [ -d "$out/archives/problems" ] && ls -d "$out/archives/problems/"*_"$robot" > /dev/null 2>&1 ||
    tar xjf "$archives/${robot}_problems.tar.bz2" -C "$out/archives"
  # The draw: Python's random with the seed, over the kinds in sorted order (stable across runs).
  python3 - "$out/archives/problems" "$robot" "$seed" "$per_kind" <<'EOF' |
import os, random, sys
folder, robot, seed, per_kind = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
rng = random.Random(f"{seed} {robot}")
for kind in sorted(k for k in os.listdir(folder) if k.endswith("_" + robot)):
    for n in sorted(rng.sample(range(6, 101), per_kind)):
        print(kind, f"{n:04d}")
EOF
  while read -r kind n; do
    problem="$out/mbm/${kind}_$n.yaml"
    if $varplan import-moveit "$out/archives/problems/$kind/scene$n.yaml" "$out/archives/problems/$kind/request$n.yaml" \
      --robot "$urdf" --srdf "$srdf" -o "$problem" > /dev/null 2> "$problem.import.txt"; then echo "$problem"; fi
  done
done
