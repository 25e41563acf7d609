#!/usr/bin/env bash
# Installs varplan into a scratch prefix, builds the example out-of-tree plugin against
# the installed package, and plans with it, selected by name.
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source_dir/docs/examples/out_of_tree_plugin" -B "$work/plugin" \
  -Dvarplan_DIR="$work/prefix/lib/cmake/varplan" -DCMAKE_CXX_FLAGS="${VARPLAN_TEST_CXX_FLAGS:-}" > "$work/configure.log"
cmake --build "$work/plugin" -j2 > "$work/build.log"
export VARPLAN_PLUGIN_PATH="$work/plugin"
"$work/prefix/bin/varplan" plugins | tee "$work/plugins.txt"
grep -q "via_point .*$work/plugin/varplan_plugin_via_point.so" "$work/plugins.txt"
grep -q "planar_polygon .*$work/prefix/lib/varplan/plugins/varplan_plugin_planar_polygon.so" "$work/plugins.txt"
# A via point beside the straight segment, in degrees like the problem: three path points.
"$work/prefix/bin/varplan" plan "$source_dir/tests/data/good/free_move.yaml" --quiet \
  --set plugins.seed=via_point --set "seed_planner.via_point.via=[-50, 30]" --json "$work/out.json"
grep -q '"status": "success"' "$work/out.json"
grep -q '"points": 3' "$work/out.json"
# Its parameter section is validated like any plugin's.
if "$work/prefix/bin/varplan" plan "$source_dir/tests/data/good/free_move.yaml" --quiet \
  --set plugins.seed=via_point --set "seed_planner.via_point.vai=[0, 0]" 2>/dev/null >/dev/null; then
  echo "a misspelled key of the out-of-tree plugin was accepted"
  exit 1
fi
echo "out-of-tree plugin: built, listed and used"
