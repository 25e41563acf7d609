#!/usr/bin/env python3
"""Runs problems through SBL and the variational optimiser for every combination of
solver and formulation, over several SBL seeds (the same seeds for every combination),
through the varplan CLI, and prints a Markdown table: median (min-max) of the length
ratio optimised/seed, the optimised least distance, iterations and optimiser time.

  tools/optimizer-benchmark.py --varplan build/release/bin/varplan --seeds 5 problems/planar/*.yaml
"""
import argparse, json, statistics, subprocess, sys


def run(varplan, problem, seed, solver, formulation, extra):
    cmd = [varplan, "plan", problem, "--quiet", "--set", f"seed_planner.rng_seed={seed}",
           "--set", f"plugins.solver={solver}", "--set", f"variational.formulation={formulation}"]
    for s in extra:
        cmd += ["--set", s]
    out = subprocess.run(cmd, capture_output=True, text=True)
    return json.loads(out.stdout)


def fmt(values, digits):
    if not values:
        return "-"
    return f"{statistics.median(values):.{digits}f} ({min(values):.{digits}f}-{max(values):.{digits}f})"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", required=True)
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--solvers", default="kinsol,newton")
    p.add_argument("--formulations", default="paper,penalty")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("problems", nargs="+")
    args = p.parse_args()
    print(f"{args.seeds} SBL seeds per problem (rng_seed 1..{args.seeds}), extra settings {args.set or 'none'}\n")
    print("| problem | DOF | solver | formulation | success | length ratio | least distance | iterations | optimiser s | converged |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for problem in args.problems:
        name = problem.rsplit("/", 1)[-1].removesuffix(".yaml")
        for solver in args.solvers.split(","):
            for formulation in args.formulations.split(","):
                ratios, clearances, iterations, times, ok, converged, dof = [], [], [], [], 0, 0, "?"
                for seed in range(1, args.seeds + 1):
                    r = run(args.varplan, problem, seed, solver, formulation, args.set)
                    dof = r.get("dof", dof)
                    if r["status"] != "success" or not r.get("optimized"):
                        continue
                    ok += 1
                    o, s = r["optimized"], r["seed"]
                    ratios.append(o["path_length"] / s["path_length"])
                    clearances.append(o["min_distance"])
                    iterations.append(o["iterations"])
                    times.append(o["time_s"])
                    converged += o["converged"]
                print(f"| {name} | {dof} | {solver} | {formulation} | {ok}/{args.seeds} | {fmt(ratios, 3)} | "
                      f"{fmt(clearances, 3)} | {fmt(iterations, 0)} | {fmt(times, 2)} | {converged}/{ok} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
