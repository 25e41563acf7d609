#!/usr/bin/env bash
# The speed-up of two local Dask workers over one on the same runs, in one run of this
# script: the first 12 problems of the planar benchmark's report half, the default pipeline,
# 2 seeds (24 runs). Needs the build (build/release) and python3-distributed.
#   bash tools/dask-speedup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH=$PWD/build/release/python VARPLAN_CLI=$PWD/build/release/bin/varplan
mapfile -t problems < <(awk '$2=="report"{print "problems/benchmark/planar/problems/"$1".yaml"}' \
  problems/benchmark/planar/SPLIT.txt | head -12)
out=$(mktemp -d)
seconds() {
  local start=$SECONDS
  /usr/bin/python3 -m varplan.bench "${problems[@]}" --pipelines default --seeds 2 --workers "$1" \
    --rows "$out/rows$1.jsonl" --quiet
  echo $((SECONDS - start))
}
one=$(seconds 1)
two=$(seconds 2)
python3 -c "print('| workers | wall s (24 runs) |\n|---|---|\n| 1 | $one |\n| 2 | $two |\n\nspeed-up of 2 over 1: %.2f' % ($one / $two))"
rm -rf "$out"
