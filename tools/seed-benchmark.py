#!/usr/bin/env python3
"""A seed planner alone over problems and RNG seeds (`varplan bench`, solver none): per
problem the success rate and the medians (min-max) of seed time, milestones and raw path
length. Every path is audited by bench.

  tools/seed-benchmark.py --seeds 20 problems/planar/*.yaml [--set plugins.seed=ompl ...]
  tools/seed-benchmark.py --from-rows rows.jsonl
"""
import argparse
import sys

from benchrows import DEFAULT_VARPLAN, read_rows, run_bench, select, spread, stem, successes, values


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", default=DEFAULT_VARPLAN)
    p.add_argument("--seeds", type=int, default=20)
    p.add_argument("--set", action="append", default=[], help="extra key=value for every run")
    p.add_argument("--rows", help="keep the bench rows here")
    p.add_argument("--from-rows", help="format these rows instead of running")
    p.add_argument("problems", nargs="*")
    args = p.parse_args()
    if args.from_rows:
        rows = read_rows(args.from_rows)
    else:
        rows = run_bench(args.varplan, args.problems, custom=[("seed", ["plugins.solver=none", *args.set])],
                         seeds=args.seeds, rows_out=args.rows)
    print(f"seed planner benchmark: {args.seeds} seeds per problem, extra settings {args.set or 'none'}\n")
    print("| problem | DOF | success | time s (median, min-max) | milestones (median, min-max) | path length (median, min-max) |")
    print("|---|---|---|---|---|---|")
    for name in dict.fromkeys(r["problem"] for r in rows):
        mine = select(rows, problem=name)
        dof = next((r["dof"] for r in mine if r.get("dof") is not None), "?")
        print(f"| {name} | {dof} | {successes(mine)} | {spread(values(mine, 'seed_s', False), 3)} "
              f"| {spread(values(mine, 'seed_milestones', False), 0)} | {spread(values(mine, 'seed_length'), 1)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
