#!/usr/bin/env python3
"""How well the paths of `varplan bench` rows keep the clearance, where free space allows:
for every successful run, its least distance over min(clearance target, start clearance, goal
clearance), the ends' clearances from `varplan check` (with --backend if given). The target
follows docs/defaults.md: the problem's `clearance`, else 0.02 m for URDF robots and 2 % of
a planar chain's reach (sum of link lengths plus half the link width).

  tools/clearance-report.py ROWS.jsonl [--backend bullet]
"""
import argparse, json, os, re, statistics, subprocess, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchrows import DEFAULT_VARPLAN, read_rows


def value(text, key):
    found = re.search(rf"^{key}:\s*(.+?)\s*(#.*)?$", text, re.M)
    return found.group(1) if found else None


def target(problem_file):
    text = open(problem_file).read()
    if value(text, "clearance"):
        return float(value(text, "clearance"))
    robot = os.path.join(os.path.dirname(problem_file), value(text, "robot"))
    if robot.endswith((".urdf", ".xml")):
        return 0.02
    chain = open(robot).read()
    lengths = [float(x) for x in re.search(r"link_lengths:\s*\[([^\]]*)\]", chain).group(1).split(",")]
    width = float(re.search(r"link_width:\s*([0-9.eE+-]+)", chain).group(1))
    return 0.02 * (sum(lengths) + width / 2)


def ends(varplan, problem_file, backend):
    cmd = [varplan, "check", problem_file] + (["--set", f"plugins.collision={backend}"] if backend else [])
    out = subprocess.run(cmd, capture_output=True, text=True).stdout
    return min(float(x) for x in re.findall(r"clearance ([0-9.eE+-]+)", out))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("rows")
    p.add_argument("--backend")
    p.add_argument("--varplan", default=DEFAULT_VARPLAN)
    args = p.parse_args()
    rows = read_rows(args.rows)
    achievable = {}
    print("| pipeline | runs | median of least distance / achievable | at least 1.0 | at least 0.9 |")
    print("|---|---|---|---|---|")
    for pipeline in sorted({r["pipeline"] for r in rows}):
        ratios = []
        for r in (r for r in rows if r["pipeline"] == pipeline and r["status"] == "success"):
            if r["file"] not in achievable:
                achievable[r["file"]] = min(target(r["file"]), ends(args.varplan, r["file"], args.backend))
            ratios.append(r["least_distance"] / achievable[r["file"]])
        if ratios:
            print(f"| {pipeline} | {len(ratios)} | {statistics.median(ratios):.2f} "
                  f"| {sum(x >= 0.999 for x in ratios)} | {sum(x >= 0.9 for x in ratios)} |")


if __name__ == "__main__":
    main()
