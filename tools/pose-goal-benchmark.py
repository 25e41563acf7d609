#!/usr/bin/env python3
"""Joint goals against pose goals on the same problems (issue 17).

For every problem (a joint-goal varplan problem, e.g. imported from MotionBenchMaker by
tools/import-staged-mbm.sh), `varplan goal-pose --link LINK` writes the pose problem of its goal;
both are planned with `varplan plan` (and --set options). Prints a Markdown summary: success
rates, the largest pose error, the chosen goal's path length against the joint goal's, times.

Usage: tools/pose-goal-benchmark.py --varplan BIN --link panda_hand --out DIR [--set K=V ...]
       [--pose-set K=V ...] PROBLEM...
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time


def plan(varplan, problem, sets, result):
    command = [varplan, "plan", problem, "--quiet", "--json", result]
    for s in sets:
        command += ["--set", s]
    started = time.monotonic()
    code = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    wall = time.monotonic() - started
    try:
        with open(result) as f:
            return json.load(f), wall, code
    except (OSError, ValueError):
        return {"status": "crashed"}, wall, code


def row(varplan, problem, args):
    name = os.path.splitext(os.path.basename(problem))[0]
    pose_problem = os.path.join(args.out, name + ".pose.yaml")
    subprocess.run([varplan, "goal-pose", problem, "--link", args.link, "-o", pose_problem], check=True,
                   stdout=subprocess.DEVNULL)
    joint, joint_wall, _ = plan(varplan, problem, args.set, os.path.join(args.out, name + ".joint.json"))
    pose, pose_wall, code = plan(varplan, pose_problem, args.set + args.pose_set,
                                 os.path.join(args.out, name + ".pose.json"))
    out = {"problem": name, "joint_status": joint["status"], "pose_status": pose["status"], "pose_exit": code,
           "joint_wall_s": joint_wall, "pose_wall_s": pose_wall}
    if joint["status"] == "success":
        out["joint_length"] = joint["optimized"]["path_length"] if joint.get("optimized") else None
    if pose["status"] == "success":
        out["pose_length"] = pose["optimized"]["path_length"] if pose.get("optimized") else None
        out["position_error"] = pose["goal_pose_error"]["position"]
        out["orientation_error"] = pose["goal_pose_error"]["orientation"]
        search = pose["goal_pose"]
        out["candidates"] = len(search["candidates"])
        out["planned"] = sum(c["status"] != "not_planned" for c in search["candidates"])
        out["ik_time_s"] = search["search_time_s"]
        out["slide_gain"] = search.get("slide_gain", 0.0)
    return out


def summary(rows):
    n = len(rows)
    joint_ok = [r for r in rows if r["joint_status"] == "success"]
    pose_ok = [r for r in rows if r["pose_status"] == "success"]
    both = [r for r in pose_ok if r in joint_ok and r.get("joint_length") and r.get("pose_length")]
    ratios = [r["pose_length"] / r["joint_length"] for r in both]
    lines = ["| measure | value |", "|---|---|",
             f"| problems | {n} |",
             f"| joint goal: success | {len(joint_ok)}/{n} |",
             f"| pose goal: success | {len(pose_ok)}/{n} |"]
    if pose_ok:
        lines += [f"| pose error, largest: position (m) | {max(r['position_error'] for r in pose_ok):.3g} |",
                  f"| pose error, largest: orientation (rad) | {max(r['orientation_error'] for r in pose_ok):.3g} |",
                  f"| distinct goal solutions, median (planned) | {statistics.median(r['candidates'] for r in pose_ok)} "
                  f"({statistics.median(r['planned'] for r in pose_ok)}) |",
                  f"| inverse kinematics time, median (s) | {statistics.median(r['ik_time_s'] for r in pose_ok):.3g} |",
                  f"| pose plan wall time, median (s) | {statistics.median(r['pose_wall_s'] for r in pose_ok):.3g} |"]
    if joint_ok:
        lines.append(f"| joint plan wall time, median (s) | {statistics.median(r['joint_wall_s'] for r in joint_ok):.3g} |")
    if ratios:
        lines += [f"| path length, pose / joint goal, median (on {len(ratios)} both solved) | {statistics.median(ratios):.3f} |",
                  f"| ... shorter with the pose goal | {sum(x < 0.999 for x in ratios)}/{len(ratios)} |"]
    slid = [r for r in pose_ok if r.get("slide_gain", 0.0) > 0.0]
    if pose_ok:
        lines.append(f"| goal slid along the goal set | {len(slid)}/{len(pose_ok)} (median gain "
                     f"{statistics.median([r['slide_gain'] for r in slid]) if slid else 0:.3g}) |")
    others = sorted({r["pose_status"] for r in rows} - {"success"})
    for status in others:
        lines.append(f"| pose goal: {status} | {sum(r['pose_status'] == status for r in rows)} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--varplan", default="build/release/bin/varplan")
    parser.add_argument("--link", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--set", action="append", default=[], help="for both runs")
    parser.add_argument("--pose-set", action="append", default=[], help="for the pose run only")
    parser.add_argument("problems", nargs="+")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    with open(os.path.join(args.out, "rows.jsonl"), "w") as f:
        for problem in args.problems:
            rows.append(row(args.varplan, problem, args))
            f.write(json.dumps(rows[-1]) + "\n")
            f.flush()
            print(json.dumps(rows[-1]), file=sys.stderr)
    print(summary(rows))


if __name__ == "__main__":
    main()
