#!/usr/bin/env bash
# Imports every staged MotionBenchMaker problem of the given robots (panda, ur5) into OUT/mbm with
# `varplan import-moveit` and prints the problem files written, one per line (a problem that does
# not import leaves its message in PROBLEM.import.txt). Usage: tools/import-staged-mbm.sh OUT ROBOT...
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1
shift
varplan=build/release/bin/varplan
mkdir -p "$out/mbm"
for robot in "$@"; do
  urdf=robots/panda/panda.urdf srdf=robots/panda/panda.srdf
  if [ "$robot" = ur5 ]; then urdf=robots/ur5_robotiq85/ur5.urdf srdf=robots/ur5_robotiq85/ur5.srdf; fi
  for dir in problems/mbm/$robot/*/; do
    for scene in "$dir"scene*.yaml; do
      n=$(basename "$scene" .yaml); n=${n#scene}
      problem="$out/mbm/$(basename "$dir")_$n.yaml"
      if $varplan import-moveit "$scene" "${dir}request$n.yaml" --robot "$urdf" --srdf "$srdf" -o "$problem" \
        > /dev/null 2> "$problem.import.txt"; then echo "$problem"; fi
    done
  done
done
