#!/usr/bin/env python3
"""Results are the same whatever the threads: `varplan plan` with VARPLAN_THREADS=1 (no worker
threads) and =4 writes the same result JSON, bit for bit, but for the stages' time_s. Each
PROBLEM may carry plan arguments after '|' (problem.yaml|--set|plugins.collision=bullet). The
problems must plan well within their time limits, also in the sanitizer builds: a run cut by
a clock is not repeatable. Usage: threads_determinism_test.py VARPLAN PROBLEM..."""
import json
import os
import subprocess
import sys


def without_times(value):
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if k != "time_s" and not k.endswith("_time_s")}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def plan(varplan, problem, threads):
    env = dict(os.environ, VARPLAN_THREADS=str(threads))
    file, *extra = problem.split("|")
    out = subprocess.run([varplan, "plan", file, "--quiet"] + extra, env=env, capture_output=True, text=True)
    return without_times(json.loads(out.stdout))


def main():
    varplan, problems = sys.argv[1], sys.argv[2:]
    failed = 0
    for problem in problems:
        one, four = plan(varplan, problem, 1), plan(varplan, problem, 4)
        if one["status"] != "success":
            print(f"{problem}: {one['status']} ({one.get('message') or one.get('error')}): it should plan")
            failed += 1
        elif one != four:
            print(f"{problem}: the results differ with 1 and 4 threads")
            failed += 1
        else:
            print(f"{problem}: {one['status']}, the same with 1 and 4 threads")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
