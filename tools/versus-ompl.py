#!/usr/bin/env python3
"""Compares pipelines with a reference pipeline over `varplan bench` rows, problem by problem
and seed by seed: success counts, and the medians of the per-run ratios (pipeline /
reference) of path length, least distance and wall time over the runs both solved, by
joint-count band. The table of docs/benchmarks.md comes from it.

  tools/versus-ompl.py --from-rows ROWS.jsonl [--reference ompl:RRTConnect+simplifyMax]
  tools/versus-ompl.py PROBLEMS... [--pipelines default,...] [--seeds 1] [--rows ROWS.jsonl]
"""
import argparse, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchrows import DEFAULT_VARPLAN, median, read_rows, run_bench

BANDS = [("2-5 joints", 2, 5), ("6-24 joints", 6, 24), ("all", 1, 10**6)]


def compare(rows, pipeline, reference, low, high):
    # A failed run may not know its joint count: take it from any run of the same problem.
    dof = {r["problem"]: r["dof"] for r in rows if r.get("dof")}
    by_key = {(r["problem"], r["seed"], r["pipeline"]): r for r in rows
              if low <= dof.get(r["problem"], 0) <= high}
    runs = [k for k in by_key if k[2] == pipeline]
    ok = lambda r: r is not None and r["status"] == "success"
    solved = sum(ok(by_key[k]) for k in runs)
    ref_solved = sum(ok(by_key.get((p, s, reference))) for p, s, _ in runs)
    length, distance, wall = [], [], []
    for p, s, _ in runs:
        mine, theirs = by_key[(p, s, pipeline)], by_key.get((p, s, reference))
        if not (ok(mine) and ok(theirs)):
            continue
        length.append(mine["path_length"] / theirs["path_length"])
        if theirs["least_distance"] and theirs["least_distance"] > 0:
            distance.append(mine["least_distance"] / theirs["least_distance"])
        wall.append(mine["wall_s"] / max(theirs["wall_s"], 1e-9))
    return len(runs), solved, ref_solved, length, distance, wall


def main():
    p = argparse.ArgumentParser()
    p.add_argument("problems", nargs="*")
    p.add_argument("--varplan", default=DEFAULT_VARPLAN)
    p.add_argument("--pipelines", default="default")
    p.add_argument("--reference", default="ompl:RRTConnect+simplifyMax")
    p.add_argument("--seeds", type=int, default=1)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--rows")
    p.add_argument("--from-rows", nargs="*")
    p.add_argument("--absolute", action="store_true",
                   help="also the medians of length, least distance and wall time per pipeline")
    args = p.parse_args()
    if args.from_rows:
        rows = read_rows(*args.from_rows)
    else:
        names = args.pipelines.split(",") + [args.reference]
        extra = [x for s in args.set for x in ("--set", s)]
        rows = run_bench(args.varplan, args.problems, pipelines=names, seeds=args.seeds, extra=extra,
                         rows_out=args.rows)
    pipelines = sorted({r["pipeline"] for r in rows} - {args.reference})
    print(f"Against {args.reference}: medians of per-run ratios over the runs both solved\n")
    print("| pipeline | joints | runs | solved | reference solved | length ratio | least-distance ratio "
          "| wall ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for pipeline in pipelines:
        for band, low, high in BANDS:
            runs, solved, ref, length, distance, wall = compare(rows, pipeline, args.reference, low, high)
            if runs:
                print(f"| {pipeline} | {band} | {runs} | {solved} | {ref} | {median(length, 2)} "
                      f"| {median(distance, 2)} | {median(wall, 2)} |")
    if args.absolute:
        print_absolute(rows, pipelines + [args.reference])


def print_absolute(rows, pipelines):
    print("\nMedians over each pipeline's own successful runs\n")
    print("| pipeline | solved | length (angle_unit) | least distance | wall (s) |")
    print("|---|---|---|---|---|")
    for pipeline in pipelines:
        mine = [r for r in rows if r["pipeline"] == pipeline]
        ok = [r for r in mine if r["status"] == "success"]
        print(f"| {pipeline} | {len(ok)}/{len(mine)} | {median([r['path_length'] for r in ok], 2)} "
              f"| {median([r['least_distance'] for r in ok], 4)} | {median([r['wall_s'] for r in ok], 2)} |")


if __name__ == "__main__":
    main()
