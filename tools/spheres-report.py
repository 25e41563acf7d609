#!/usr/bin/env python3
"""The table of docs/spheres.md from `varplan bench` rows: per pipeline, success (as audited),
medians of planning time (seed + shortener + optimiser stages, loading excluded), wall time,
length and least distance, and the median per-problem ratio of wall time to the reference
pipeline's in the same run.

  tools/spheres-report.py ROWS.jsonl [--reference ompl:RRTConnect+simplifyMax+spheres]
"""
import argparse, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import statistics

from benchrows import read_rows


def planning_s(row):
    return sum(row.get(k) or 0.0 for k in ("seed_s", "shortener_s", "optimizer_s"))


def median(vals):
    return statistics.median(vals) if vals else None


def fmt(x, digits=3):
    return "-" if x is None else f"{x:.{digits}g}"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("rows")
    p.add_argument("--reference", default="ompl:RRTConnect+simplifyMax+spheres")
    args = p.parse_args()
    rows = read_rows(args.rows)
    pipelines = sorted({r["pipeline"] for r in rows})
    by_key = {(r["problem"], r["pipeline"]): r for r in rows}
    print("| pipeline | success | median planning s | median wall s | wall / reference | median length (rad) "
          "| median least distance (m) |")
    print("|---|---|---|---|---|---|---|")
    for name in pipelines:
        mine = [r for r in rows if r["pipeline"] == name]
        ok = [r for r in mine if r["status"] == "success"]
        ratios = []
        for r in ok:
            ref = by_key.get((r["problem"], args.reference))
            if ref is not None and ref["status"] == "success" and name != args.reference:
                ratios.append(r["wall_s"] / max(ref["wall_s"], 1e-9))
        print(f"| {name} | {len(ok)}/{len(mine)} | {fmt(median([planning_s(r) for r in ok]))} "
              f"| {fmt(median([r['wall_s'] for r in ok]))} | {fmt(median(ratios))} "
              f"| {fmt(median([r['path_length'] for r in ok]))} | {fmt(median([r['least_distance'] for r in ok]))} |")


if __name__ == "__main__":
    main()
