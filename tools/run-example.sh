#!/usr/bin/env bash
# Installs the dependencies (as root), builds varplan and plans the bundled example,
# writing the result JSON to stdout (everything else to stderr) and a picture to
# build/example.svg.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh >&2
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j"${VARPLAN_JOBS:-2}" --target varplan_product >&2
problem=${1:-problems/planar/six_link_five_obstacles.yaml}
build/release/bin/varplan check "$problem" >&2
build/release/bin/varplan plan "$problem" --svg build/example.svg
echo "picture: build/example.svg" >&2
