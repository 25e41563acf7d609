#!/usr/bin/env python3
"""The beyond-the-paper measurements (docs/beyond-the-paper.md) as formatters over
`varplan bench` rows:

1. the straight line + smooth penalty against the problem's own pipeline (SBL + variational)
   on each problem: whether the straight segment collides, success, length, least distance,
   wall time (the problem's pipeline over --seeds seeds, medians; the straight line is
   deterministic: one run);
2. multi-start (multi_start.seeds = K): best-of-K length against the single seed 1 run,
   distinct topologies, and wall time on 1 thread against 2 threads (the speed-up).

  tools/beyond-paper-benchmark.py --seeds 5 --k 8 problems/planar/*.yaml problems/spatial/*.yaml
"""
import argparse

from benchrows import DEFAULT_VARPLAN, median, run_bench, select, successes, values


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", default=DEFAULT_VARPLAN)
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--k", type=int, default=8)
    p.add_argument("--part", choices=["all", "smooth", "multi-start"], default="all")
    p.add_argument("problems", nargs="+")
    args = p.parse_args()
    if args.part != "multi-start":
        smooth_table(args)
    if args.part != "smooth":
        multi_start_table(args)


def smooth_table(args):
    own = run_bench(args.varplan, args.problems, custom=[("file", [])], seeds=args.seeds)
    once = run_bench(args.varplan, args.problems, pipelines=["straight+smooth"],
                     custom=[("probe", ["plugins.seed=straight_line", "plugins.solver=none"])], seeds=1)
    print("| problem | straight segment | pipeline | success | median length | median least distance | median wall s |")
    print("|---|---|---|---|---|---|---|")
    for name in dict.fromkeys(r["problem"] for r in own):
        probe = select(once, problem=name, pipeline="probe")[0]
        collides = "free" if probe["status"] == "success" else "collides"
        mine = select(own, problem=name)
        print(f"| {name} | {collides} | sbl + variational ({args.seeds} seeds) | {successes(mine)} "
              f"| {median(values(mine, 'path_length'), 1)} | {median(values(mine, 'least_distance'), 4)} "
              f"| {median(values(mine, 'wall_s', False), 2)} |")
        smooth = select(once, problem=name, pipeline="straight+smooth")
        rounds = smooth[0].get("rounds") if smooth[0].get("rounds") is not None else "-"
        print(f"| {name} | {collides} | straight line + smooth ({rounds} rounds) | {successes(smooth)} "
              f"| {median(values(smooth, 'path_length'), 1)} | {median(values(smooth, 'least_distance'), 4)} "
              f"| {median(values(smooth, 'wall_s', False), 2)} |", flush=True)


def multi_start_table(args):
    k = args.k
    rows = run_bench(args.varplan, args.problems, seeds=1,
                     custom=[("single", []), ("threads1", [f"multi_start.seeds={k}", "multi_start.threads=1"]),
                             ("threads2", [f"multi_start.seeds={k}", "multi_start.threads=2"])])
    print(f"\n| problem | single seed length | best of {k} length | gain | topologies | wall 1 thread s | wall 2 threads s | speed-up |")
    print("|---|---|---|---|---|---|---|---|")
    for name in dict.fromkeys(r["problem"] for r in rows):
        single, one, two = (select(rows, problem=name, pipeline=p)[0] for p in ("single", "threads1", "threads2"))
        if one["status"] != "success" or one.get("multi_start_wall_s") is None:
            print(f"| {name} | - | {one['status']} | | | | | |")
            continue
        s = single.get("path_length") if single["status"] == "success" else None
        best = one["path_length"]
        gain = f"{best / s:.3f}" if s else "-"
        w1, w2 = one["multi_start_wall_s"], two.get("multi_start_wall_s") or float("nan")
        print(f"| {name} | {s if s is None else f'{s:.1f}'} | {best:.1f} | {gain} | {one['multi_start_topologies']} "
              f"| {w1:.2f} | {w2:.2f} | {w1 / w2:.2f} |", flush=True)


if __name__ == "__main__":
    main()
