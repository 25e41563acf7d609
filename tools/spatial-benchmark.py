#!/usr/bin/env python3
"""MotionBenchMaker problems through varplan with each 3D backend, as formatters over
`varplan bench` rows.

Imports every sceneNNNN/requestNNNN pair under PROBLEMS (`varplan import-moveit`), then for
each backend runs `varplan bench --backend B --audit-backend OTHER`: every path is planned
with B and re-checked by the other backend (certified and densely sampled). Prints one row
per problem and backend, then a summary: success rate (the planner's own certificate),
re-checked free by the other backend, median lengths (rad), least distance (m, by the
other backend) and times.

  tools/spatial-benchmark.py --robot robots/panda/panda.urdf --srdf robots/panda/panda.srdf problems/mbm/panda
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile

from benchrows import DEFAULT_VARPLAN, median, run_bench, select


def import_problems(args, work):
    problems = []
    for kind in sorted(os.listdir(args.problems)):
        scenes = sorted(glob.glob(os.path.join(args.problems, kind, "scene*.yaml")))
        for scene in scenes[: args.per_kind or None]:
            number = os.path.basename(scene)[5:9]
            problem = os.path.join(work, f"{kind}_{number}.yaml")
            cmd = [args.varplan, "import-moveit", scene, os.path.join(args.problems, kind, f"request{number}.yaml"),
                   "--robot", args.robot, "-o", problem] + (["--srdf", args.srdf] if args.srdf else [])
            done = subprocess.run(cmd, capture_output=True, text=True)
            if done.returncode != 0:
                print(f"import of {kind}/{number} failed: {done.stderr.strip()}", file=sys.stderr)
                continue
            problems.append(problem)
    return problems


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", default=DEFAULT_VARPLAN)
    p.add_argument("--robot", required=True)
    p.add_argument("--srdf")
    p.add_argument("--backends", default="fcl,bullet")
    p.add_argument("--per-kind", type=int, default=0, help="at most this many problems per scene kind (0: all)")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--rows", help="also keep the bench rows here (one file per backend: ROWS.BACKEND)")
    p.add_argument("problems")
    args = p.parse_args()
    backends = args.backends.split(",")
    problems = import_problems(args, tempfile.mkdtemp(prefix="varplan-mbm-"))
    rows = {}
    for backend in backends:
        other = next((b for b in ("fcl", "bullet") if b != backend), backend)
        extra = ["--backend", backend, "--audit-backend", other] + [a for s in args.set for a in ("--set", s)]
        rows[backend] = run_bench(args.varplan, problems, custom=[(backend, [])], extra=extra,
                                  rows_out=f"{args.rows}.{backend}" if args.rows else None)
    print(f"settings: {args.set or 'defaults'}; backends {backends}\n")
    print("| problem | backend | status | re-checked | seed length | length | least distance | seed s | optimiser s | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    fmt = lambda v, d: "-" if v is None else f"{v:.{d}f}"
    for backend in backends:
        for r in rows[backend]:
            checked = "free" if r["status"] == "success" else ("NOT FREE" if r["status"] == "collides" else "-")
            print(f"| {r['problem']} | {backend} | {r['plan_status']} | {checked} | {fmt(r.get('seed_length'), 2)} "
                  f"| {fmt(r.get('path_length'), 2)} | {fmt(r.get('least_distance'), 4)} | {fmt(r.get('seed_s'), 2)} "
                  f"| {fmt(r.get('optimizer_s'), 2)} | {r['wall_s']:.1f} |")
    print("\n| backend | success | re-checked free by the other | median seed length | median length | median least distance | median seed s | median optimiser s | median wall s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for backend in backends:
        mine = rows[backend]
        ok = [r for r in mine if r["plan_status"] == "success"]
        free = select(mine, status="success")
        pick = lambda key: [r[key] for r in ok if r.get(key) is not None]
        print(f"| {backend} | {len(ok)}/{len(mine)} | {len(free)}/{len(ok)} | {median(pick('seed_length'), 2)} "
              f"| {median(pick('path_length'), 2)} | {median(pick('least_distance'), 4)} | {median(pick('seed_s'), 2)} "
              f"| {median(pick('optimizer_s'), 2)} | {median(pick('wall_s'), 1)} |")


if __name__ == "__main__":
    main()
