#!/usr/bin/env python3
"""Two builds of varplan on the same problems, alternating on one core.

Each problem is planned with the defaults by build A and build B in turn (A, B, then B, A on
the next repetition, ...), pinned to one core (`taskset -c CORE`), so that both see the same
machine load; the two cores of a shared machine need not run alike. Prints how many results
are the same (status, path length and least distance to 1e-9), the ones that differ, and for
wall time, the stages' time (seed, shortener, optimiser: the `time_s` of the JSON's stage
objects) and the optimiser's time: each build's median over the problems of its per-problem
medians, and the median of the per-problem ratios B / A.

A build is a directory holding `bin/varplan` and `lib/` (a copy of build/release's: its core
library and plugins, found through LD_LIBRARY_PATH). Usage:
  tools/compare-builds.py BUILD_A BUILD_B PROBLEM_LIST [--repeat N] [--core C] [-- PLAN ARGS]
"""
import argparse
import json
import os
import statistics
import subprocess
import time


def plan(build, problem, core, extra):
    env = dict(os.environ, LD_LIBRARY_PATH=os.path.abspath(os.path.join(build, "lib")))
    command = ["taskset", "-c", core, os.path.join(build, "bin", "varplan"), "plan", problem] + extra
    start = time.monotonic()
    out = subprocess.run(command, env=env, capture_output=True, text=True).stdout
    wall = time.monotonic() - start
    try:
        result = json.loads(out)
    except json.JSONDecodeError:
        result = {}
    stages = [v for v in result.values() if isinstance(v, dict) and "time_s" in v]
    final = result.get("optimized") or {}  # null when no stage optimised (no seed)
    key = (result.get("status"), round(final.get("path_length", -1.0), 9),
           round(final.get("min_distance", -1.0), 9))
    return {"wall": wall, "stages": sum(s["time_s"] for s in stages),
            "optimizer": final.get("time_s", 0.0), "key": key}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build_a")
    parser.add_argument("build_b")
    parser.add_argument("problem_list", help="a file naming one problem file per line")
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--core", default="1")
    parser.add_argument("plan_args", nargs="*", help="after --: passed to varplan plan")
    args = parser.parse_args()
    problems = open(args.problem_list).read().split()
    builds = [args.build_a, args.build_b]
    runs = {b: {p: [] for p in problems} for b in builds}
    for p in problems:
        for r in range(args.repeat):
            for b in builds if r % 2 == 0 else builds[::-1]:
                runs[b][p].append(plan(b, p, args.core, args.plan_args))
    a, b = builds
    differ = [p for p in problems if runs[a][p][0]["key"] != runs[b][p][0]["key"]]
    print(f"same result {len(problems) - len(differ)}/{len(problems)}")
    for p in differ:
        print(f"  differs {os.path.basename(p)}: {runs[a][p][0]['key']} -> {runs[b][p][0]['key']}")
    for what in ("wall", "stages", "optimizer"):
        med = {x: {p: statistics.median(r[what] for r in runs[x][p]) for p in problems} for x in builds}
        ratio = statistics.median(med[b][p] / max(med[a][p], 1e-9) for p in problems)
        print(f"{what}: median {statistics.median(med[a].values()):.4f} s -> "
              f"{statistics.median(med[b].values()):.4f} s; per-problem ratio median {ratio:.3f}")


if __name__ == "__main__":
    main()
