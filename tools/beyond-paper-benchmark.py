#!/usr/bin/env python3
"""Issue 8's measurements through the varplan CLI, printed as Markdown:

1. straight line + smooth penalty against SBL + variational (the paper) on each problem:
   whether the straight segment collides, success, length, least distance, time
   (SBL over --seeds seeds, median; the straight line is deterministic: one run);
2. multi-start (multi_start.seeds = K): best-of-K length against the single seed 1 run,
   distinct topologies, and wall time on 1 thread against 2 threads (the speed-up).

  tools/beyond-paper-benchmark.py --varplan build/release/bin/varplan --seeds 5 --k 8 \\
      problems/planar/*.yaml problems/spatial/*.yaml
"""
import argparse, json, statistics, subprocess, time


def plan(varplan, problem, sets):
    cmd = [varplan, "plan", problem, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    start = time.monotonic()
    out = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - start
    try:
        return json.loads(out.stdout), wall
    except ValueError:
        return {"status": f"exit {out.returncode}"}, wall


def final(result):
    o = result.get("optimized") or {}
    if o.get("path_length") is not None and result.get("status") == "success" and not o.get("returned_seed"):
        return o
    return result.get("seed") or {}


def med(values, digits):
    return f"{statistics.median(values):.{digits}f}" if values else "-"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", required=True)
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
    print("| problem | straight segment | pipeline | success | median length | median least distance | median wall s |")
    print("|---|---|---|---|---|---|---|")
    for problem in args.problems:
        name = problem.rsplit("/", 1)[-1].removesuffix(".yaml")
        probe, _ = plan(args.varplan, problem, ["plugins.seed=straight_line", "plugins.solver=none"])
        collides = "collides" if probe.get("status") != "success" else "free"
        runs = [plan(args.varplan, problem, [f"seed_planner.rng_seed={s}"]) for s in range(1, args.seeds + 1)]
        ok = [(r, w) for r, w in runs if r.get("status") == "success"]
        print(f"| {name} | {collides} | sbl + variational ({args.seeds} seeds) | {len(ok)}/{len(runs)} "
              f"| {med([final(r)['path_length'] for r, _ in ok], 1)} | {med([final(r)['min_distance'] for r, _ in ok], 4)} "
              f"| {med([w for _, w in runs], 2)} |")
        smooth, wall = plan(args.varplan, problem, ["plugins.seed=straight_line", "variational.potential=smooth"])
        good = smooth.get("status") == "success"
        f = final(smooth) if good else {}
        rounds = (smooth.get("optimized") or {}).get("rounds", "-")
        print(f"| {name} | {collides} | straight line + smooth ({rounds} rounds) | {1 if good else 0}/1 "
              f"| {f.get('path_length', float('nan')):.1f} | {f.get('min_distance', float('nan')):.4f} | {wall:.2f} |", flush=True)


def multi_start_table(args):
    print(f"\n| problem | single seed length | best of {args.k} length | gain | topologies | wall 1 thread s | wall 2 threads s | speed-up |")
    print("|---|---|---|---|---|---|---|---|")
    for problem in args.problems:
        name = problem.rsplit("/", 1)[-1].removesuffix(".yaml")
        single, _ = plan(args.varplan, problem, [])
        one, _ = plan(args.varplan, problem, [f"multi_start.seeds={args.k}", "multi_start.threads=1"])
        two, _ = plan(args.varplan, problem, [f"multi_start.seeds={args.k}", "multi_start.threads=2"])
        if one.get("status") != "success" or "multi_start" not in one:
            print(f"| {name} | - | {one.get('status')} | | | | | |")
            continue
        m1, m2 = one["multi_start"], two["multi_start"]
        best = m1["runs"][m1["best"]]["path_length"]
        s = final(single).get("path_length") if single.get("status") == "success" else None
        gain = f"{best / s:.3f}" if s else "-"
        print(f"| {name} | {s:.1f} | {best:.1f} | {gain} | {m1['topologies']} | {m1['wall_s']:.2f} | {m2['wall_s']:.2f} "
              f"| {m1['wall_s'] / m2['wall_s']:.2f} |", flush=True)


if __name__ == "__main__":
    main()
