#!/usr/bin/env bash
# Plans a problem, writes its viewer page with `varplan view`, and checks the page in headless
# Chromium (browser_test.mjs). Usage:
#   browser_test.sh VARPLAN NODE_MODULES OUT_PREFIX PROBLEM
#   browser_test.sh VARPLAN NODE_MODULES OUT_PREFIX --moveit SCENE REQUEST URDF SRDF
set -euo pipefail
varplan=$1 node_modules=$2 out=$3 problem=$4
chromium=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  echo "SKIP: no Chromium at $chromium (Debian's package chromium)"
  exit 77
fi
mkdir -p "$(dirname "$out")"
if [ "$problem" = --moveit ]; then  # a MotionBenchMaker scene and request, imported first
  problem=$out.problem.yaml
  "$varplan" import-moveit "$5" "$6" --robot "$7" --srdf "$8" -o "$problem" > /dev/null
fi
"$varplan" plan "$problem" --quiet --json "$out.json"
"$varplan" view "$problem" "$out.json" -o "$out.html"
if grep -Eq '<script[^>]+src=|<link[^>]+href=' "$out.html"; then
  echo "FAIL: $out.html loads a script or stylesheet from elsewhere"
  exit 1
fi
# An ES module resolves its imports from its own folder: run a copy beside node_modules.
runner="$(dirname "$node_modules")/browser_test.mjs"
cp "$(dirname "$0")/browser_test.mjs" "$runner"
node "$runner" "$out.html" "$out"
