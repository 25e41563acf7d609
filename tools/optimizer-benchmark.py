#!/usr/bin/env python3
"""SBL and the variational optimiser for every solver x formulation, over the same SBL seeds
(`varplan bench`, one custom pipeline each): median (min-max) of the length ratio
optimised/seed, the optimised least distance, iterations, optimiser time, converged runs.

  tools/optimizer-benchmark.py --seeds 5 problems/planar/*.yaml
  tools/optimizer-benchmark.py --from-rows rows.jsonl
"""
import argparse
import sys

from benchrows import DEFAULT_VARPLAN, read_rows, run_bench, select, spread, successes


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", default=DEFAULT_VARPLAN)
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--solvers", default="kinsol,newton")
    p.add_argument("--formulations", default="paper,penalty")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--rows", help="keep the bench rows here")
    p.add_argument("--from-rows", help="format these rows instead of running")
    p.add_argument("problems", nargs="*")
    args = p.parse_args()
    combos = [(s, f) for s in args.solvers.split(",") for f in args.formulations.split(",")]
    if args.from_rows:
        rows = read_rows(args.from_rows)
    else:
        custom = [(f"{s}/{f}", ["plugins.seed=sbl", f"plugins.solver={s}", f"variational.formulation={f}", *args.set])
                  for s, f in combos]
        rows = run_bench(args.varplan, args.problems, custom=custom, seeds=args.seeds, rows_out=args.rows)
    print(f"{args.seeds} SBL seeds per problem (rng_seed 1..{args.seeds}), extra settings {args.set or 'none'}\n")
    print("| problem | DOF | solver | formulation | success | length ratio | least distance | iterations | optimiser s | converged |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in dict.fromkeys(r["problem"] for r in rows):
        for solver, formulation in combos:
            mine = select(rows, problem=name, pipeline=f"{solver}/{formulation}")
            ok = [r for r in mine if r["status"] == "success" and r.get("optimized_length") is not None]
            dof = next((r["dof"] for r in mine if r.get("dof") is not None), "?")
            ratios = [r["optimized_length"] / r["seed_length"] for r in ok]
            print(f"| {name} | {dof} | {solver} | {formulation} | {successes(mine)} | {spread(ratios, 3)} "
                  f"| {spread([r['optimized_least_distance'] for r in ok], 3)} | {spread([r['iterations'] for r in ok], 0)} "
                  f"| {spread([r['optimizer_s'] for r in ok], 2)} | {sum(bool(r['converged']) for r in ok)}/{len(ok)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
