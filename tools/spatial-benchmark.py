#!/usr/bin/env python3
"""MotionBenchMaker problems through varplan with each 3D backend.

Imports every sceneNNNN/requestNNNN pair under PROBLEMS (with `varplan import-moveit`),
plans each with every backend, re-checks every returned path with every other backend
(`varplan check --path`: certified and densely sampled), and prints one Markdown row
per problem and backend, then a summary: success rate, median length (rad), median
least distance (m) and median time per phase.

  tools/spatial-benchmark.py --varplan build/release/bin/varplan \\
      --robot robots/panda/panda.urdf --srdf robots/panda/panda.srdf \\
      problems/mbm/panda
"""
import argparse, glob, json, os, statistics, subprocess, sys, tempfile, time


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def median(values, digits):
    return f"{statistics.median(values):.{digits}f}" if values else "-"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", required=True)
    p.add_argument("--robot", required=True)
    p.add_argument("--srdf")
    p.add_argument("--backends", default="fcl,bullet")
    p.add_argument("--check-with", default="fcl,bullet", help="backends that re-check every success (others than the planner's)")
    p.add_argument("--per-kind", type=int, default=0, help="at most this many problems per scene kind (0: all)")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--rows", help="also write one JSON line per run here")
    p.add_argument("problems")
    args = p.parse_args()
    backends = args.backends.split(",")
    checkers = args.check_with.split(",")
    work = tempfile.mkdtemp(prefix="varplan-mbm-")
    rows = []
    print(f"settings: {args.set or 'defaults'}; backends {backends}\n")
    print("| problem | backend | status | seed length | length | least distance | seed s | optimiser s | wall s | re-checked |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for kind in sorted(os.listdir(args.problems)):
        scenes = sorted(glob.glob(os.path.join(args.problems, kind, "scene*.yaml")))
        if args.per_kind:
            scenes = scenes[: args.per_kind]
        for scene in scenes:
            number = os.path.basename(scene)[5:9]
            request = os.path.join(args.problems, kind, f"request{number}.yaml")
            name = f"{kind}/{number}"
            problem = os.path.join(work, f"{kind}_{number}.yaml")
            cmd = [args.varplan, "import-moveit", scene, request, "--robot", args.robot, "-o", problem]
            if args.srdf:
                cmd += ["--srdf", args.srdf]
            imported = run(cmd)
            if imported.returncode != 0:
                print(f"| {name} | - | import failed: {imported.stderr.strip()} |")
                continue
            for backend in backends:
                result_file = f"{problem}.{backend}.json"
                cmd = [args.varplan, "plan", problem, "--quiet", "--json", result_file,
                       "--set", f"plugins.collision={backend}"]
                for s in args.set:
                    cmd += ["--set", s]
                start = time.monotonic()
                planned = run(cmd)
                wall = time.monotonic() - start
                try:
                    result = json.load(open(result_file))
                except (OSError, ValueError):
                    result = {"status": f"exit {planned.returncode}: {planned.stderr.strip()[-200:]}"}
                row = {"problem": name, "backend": backend, "status": result.get("status"), "wall_s": wall,
                       "exit": planned.returncode}
                seed = result.get("seed") or {}
                optimized = result.get("optimized") or {}
                row.update(seed_length=seed.get("path_length"), seed_s=result.get("seed_time_s", seed.get("time_s")),
                           optimiser_s=optimized.get("time_s"))
                final = optimized if optimized.get("path_length") is not None and not optimized.get("returned_seed") else seed
                row.update(length=final.get("path_length"), least_distance=final.get("min_distance"))
                checks = []
                if result.get("status") == "success":
                    for other in checkers:
                        if other == backend:
                            continue
                        checked = run([args.varplan, "check", problem, "--path", result_file,
                                       "--set", f"plugins.collision={other}"])
                        checks.append(f"{other}: {'free' if checked.returncode == 0 else 'NOT FREE'}")
                        row[f"checked_by_{other}"] = checked.returncode == 0
                row["checks"] = ", ".join(checks)
                rows.append(row)
                fmt = lambda v, d: "-" if v is None else f"{v:.{d}f}"
                print(f"| {name} | {backend} | {row['status']} | {fmt(row['seed_length'], 2)} | {fmt(row['length'], 2)} "
                      f"| {fmt(row['least_distance'], 4)} | {fmt(row['seed_s'], 2)} | {fmt(row['optimiser_s'], 2)} "
                      f"| {wall:.1f} | {row['checks'] or '-'} |", flush=True)
    if args.rows:
        with open(args.rows, "w") as out:
            for row in rows:
                out.write(json.dumps(row) + "\n")
    print("\n| backend | success | re-checked free | median seed length | median length | median least distance | median seed s | median optimiser s | median wall s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for backend in backends:
        mine = [r for r in rows if r["backend"] == backend]
        ok = [r for r in mine if r["status"] == "success"]
        free = [r for r in ok if all(v for k, v in r.items() if k.startswith("checked_by_"))]
        # (a success no other backend re-checked counts as free only by its own certificate)
        pick = lambda key: [r[key] for r in ok if r.get(key) is not None]
        print(f"| {backend} | {len(ok)}/{len(mine)} | {len(free)}/{len(ok)} | {median(pick('seed_length'), 2)} "
              f"| {median(pick('length'), 2)} | {median(pick('least_distance'), 4)} | {median(pick('seed_s'), 2)} "
              f"| {median(pick('optimiser_s'), 2)} | {median(pick('wall_s'), 1)} |")


if __name__ == "__main__":
    main()
