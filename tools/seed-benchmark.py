#!/usr/bin/env python3
"""Runs a seed planner over problems and RNG seeds through the varplan CLI and prints,
per problem, the success rate and the medians (with min-max) of seed time, milestones
and raw path length. Every run is certified by varplan itself (status success).

  tools/seed-benchmark.py --varplan build/release/bin/varplan --seeds 20 problems/planar/*.yaml
"""
import argparse, json, statistics, subprocess, sys


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", required=True)
    p.add_argument("--seeds", type=int, default=20)
    p.add_argument("--set", action="append", default=[], help="extra --set for every run")
    p.add_argument("problems", nargs="+")
    args = p.parse_args()
    print(f"seed planner benchmark: {args.seeds} seeds per problem, extra settings {args.set or 'none'}\n")
    print("| problem | DOF | success | time s (median, min-max) | milestones (median, min-max) | path length (median, min-max) |")
    print("|---|---|---|---|---|---|")
    for problem in args.problems:
        times, milestones, lengths, dof, ok = [], [], [], "?", 0
        for seed in range(1, args.seeds + 1):
            cmd = [args.varplan, "plan", problem, "--quiet", "--set", f"seed_planner.rng_seed={seed}",
                   "--set", "plugins.solver=none"]
            for s in args.set:
                cmd += ["--set", s]
            out = subprocess.run(cmd, capture_output=True, text=True)
            result = json.loads(out.stdout)
            dof = result.get("dof", dof)
            seed_summary = result.get("seed") or {}
            if "time_s" in seed_summary:
                times.append(seed_summary["time_s"])
            if "milestones" in seed_summary:
                milestones.append(seed_summary["milestones"])
            if result["status"] == "success":
                ok += 1
                lengths.append(seed_summary["path_length"])

        def fmt(values, digits):
            if not values:
                return "-"
            return f"{statistics.median(values):.{digits}f} ({min(values):.{digits}f}-{max(values):.{digits}f})"

        name = problem.rsplit("/", 1)[-1].removesuffix(".yaml")
        print(f"| {name} | {dof} | {ok}/{args.seeds} | {fmt(times, 3)} | {fmt(milestones, 0)} | {fmt(lengths, 1)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
