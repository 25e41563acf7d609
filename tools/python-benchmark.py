#!/usr/bin/env python3
"""Python planning: two plans in two threads against the same two in sequence, and a
Planner's per-query time against a fresh varplan.plan per query. One run, medians.

    PYTHONPATH=build/release/python /usr/bin/python3 tools/python-benchmark.py [--repeats 5]

Run from the repository's root. Prints a Markdown table.
"""

import argparse
import os
import statistics
import subprocess
import tempfile
import threading
import time

import varplan

# One plan twice (the same rng_seed: the same work), long enough that thread start-up is noise:
# the default pipeline (an OMPL RRTConnect seed) and two with SBL seeds, planar and spatial.
SHELF = "problems/spatial/seven_dof_shelf.yaml"
SNAKE = "problems/spatial/snake_16_window.yaml"
CHAIN = "problems/scaling/chain_24.yaml"
PAIRS = {
    "default pipeline (OMPL seed)": [(SHELF, {"seed_planner.rng_seed": s}) for s in (1, 1)],
    "plugins.seed: sbl (planar_polygon)": [(CHAIN, {"plugins.seed": "sbl"})] * 2,
    "plugins.seed: sbl (bullet)": [(SNAKE, {"plugins.seed": "sbl"})] * 2,
}
MBM = "problems/mbm/panda/box_panda"


def panda_problem(folder):
    """A MotionBenchMaker Panda problem, imported with the build's varplan."""
    out = os.path.join(folder, "box_panda_0001.yaml")
    subprocess.run([os.environ.get("VARPLAN_CLI", "build/release/bin/varplan"), "import-moveit",
                    MBM + "/scene0001.yaml", MBM + "/request0001.yaml", "--robot", "robots/panda/panda.urdf",
                    "--srdf", "robots/panda/panda.srdf", "-o", out], check=True, capture_output=True)
    return out


def timed(body):
    start = time.perf_counter()
    body()
    return time.perf_counter() - start


def in_sequence(pair):
    for problem, overrides in pair:
        varplan.plan(problem, set=overrides)


def in_threads(pair):
    threads = [threading.Thread(target=varplan.plan, args=run) for run in pair]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def per_query(problem, repeats):
    """Median seconds of a fresh varplan.plan, of Planner.plan (same start and goal), and of
    making the Planner (the loading a query saves)."""
    document = varplan.plan(problem).json
    start, goal = document["path"][0], document["path"][-1]
    made = [timed(lambda: varplan.Planner(problem)) for _ in range(repeats)]
    planner = varplan.Planner(problem)
    fresh = [timed(lambda: varplan.plan(problem)) for _ in range(repeats)]
    reused = [timed(lambda: planner.plan(start, goal)) for _ in range(repeats)]
    return statistics.median(fresh), statistics.median(reused), statistics.median(made)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    print("| measurement | median | ratio |")
    print("|---|---|---|")
    for label, pair in PAIRS.items():
        in_sequence(pair)  # warm the plugin libraries and the file cache
        sequence = [timed(lambda: in_sequence(pair)) for _ in range(args.repeats)]
        threads = [timed(lambda: in_threads(pair)) for _ in range(args.repeats)]
        s, t = statistics.median(sequence), statistics.median(threads)
        print("| %s, %s: the same plan twice in sequence | %.3f s | |" % (os.path.basename(pair[0][0]), label, s))
        print("| the same two in two Python threads | %.3f s | %.2f of sequence |" % (t, t / s))
    with tempfile.TemporaryDirectory() as folder:
        for problem in ["problems/planar/six_link_five_obstacles.yaml", panda_problem(folder)]:
            fresh, reused, made = per_query(problem, args.repeats)
            name = os.path.basename(problem)
            print("| %s: fresh varplan.plan per query | %.4f s | |" % (name, fresh))
            print("| %s: Planner.plan per query | %.4f s | %.2f of fresh |" % (name, reused, reused / fresh))
            print("| %s: making the Planner (loading) | %.4f s | |" % (name, made))


if __name__ == "__main__":
    main()
