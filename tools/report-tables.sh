#!/usr/bin/env bash
# The tables of one `varplan bench` rows file for the reports (tools/report-versus-ompl.sh,
# tools/report-unseen.sh): a heading, tools/versus-ompl.py's table against OMPL + simplifier,
# then tools/clearance-report.py's (its options after the title).
# Usage: bash tools/report-tables.sh ROWS TITLE [CLEARANCE-REPORT OPTIONS...]
set -euo pipefail
cd "$(dirname "$0")/.."
rows=$1 title=$2
shift 2
echo; echo "## $title"
/usr/bin/python3 tools/versus-ompl.py --from-rows "$rows" --absolute
echo; echo "Clearance kept where free space allows (least distance over min(target, start, goal clearance))"; echo
/usr/bin/python3 tools/clearance-report.py "$rows" "$@"
