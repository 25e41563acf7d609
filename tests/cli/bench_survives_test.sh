#!/bin/sh
# varplan bench survives runs that abort or hang: their rows say so, the next run succeeds, and
# a hanging run is killed at --run-timeout, not after its own (ignored) time limit. The problem
# is a free two-link move, so the runs that should succeed take a fraction of the 3 s even under
# the sanitizers on a loaded machine (an SBL run on six links once took longer there).
# Usage: bench_survives_test.sh VARPLAN FAULTY_PLUGIN_DIR PROBLEM ROWS
set -eu
varplan=$1 plugins=$2 problem=$3 rows=$4
start=$(date +%s)
VARPLAN_PLUGIN_PATH=$plugins "$varplan" bench "$problem" --seeds 1 --quiet --pipelines sbl \
  --pipeline 'abort=plugins.seed=aborting_planner' --pipeline 'hang=plugins.seed=hanging_planner' \
  --pipeline 'after=plugins.seed=straight_line' --run-timeout 3 --rows "$rows" > /dev/null
elapsed=$(( $(date +%s) - start ))
fail() { echo "FAIL: $*"; cat "$rows"; exit 1; }
grep '"pipeline":"abort"' "$rows" | grep -q '"status":"signal 6 (SIGABRT)"' || fail "the aborting run's row"
grep '"pipeline":"hang"' "$rows" | grep -q '"status":"timeout"' || fail "the hanging run's row"
grep '"pipeline":"after"' "$rows" | grep -q '"status":"success"' || fail "the run after them"
[ "$(wc -l < "$rows")" -eq 4 ] || fail "expected 4 rows"
# The hanging run is killed at 3 s; the whole bench takes far less than the problem's 30 s limit.
[ "$elapsed" -lt 25 ] || fail "the bench took ${elapsed} s"
echo "ok: 4 rows in ${elapsed} s"
