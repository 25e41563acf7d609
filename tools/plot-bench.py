#!/usr/bin/python3
"""Plots from `varplan bench --rows` and the relaxation Google Benchmark, with matplotlib.

  tools/plot-bench.py --rows rows.jsonl [--rows more.jsonl] --scaling relaxation.json --out docs/figures

Writes bench_length_vs_clearance.png (one panel per problem: every successful run, by
pipeline), bench_wall_time.png (wall time per pipeline and problem, log scale) and, from the
Google Benchmark JSON (--benchmark_out_format=json), scaling_dof.png and scaling_mesh.png
(time per solver iteration and per whole optimisation against DOF and mesh points, log-log,
with the least-squares slope: the fitted growth exponent, printed too).
"""
import argparse, json, math, os
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def load_rows(files):
    rows = []
    for f in files:
        with open(f) as handle:
            rows += [json.loads(line) for line in handle if line.strip()]
    return rows


def slope(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def bench_plots(rows, out):
    problems = sorted({r["problem"] for r in rows})
    pipelines = sorted({r["pipeline"] for r in rows})
    cols = min(4, len(problems))
    grid = (len(problems) + cols - 1) // cols
    fig, axes = plt.subplots(grid, cols, figsize=(4.5 * cols, 3.8 * grid), squeeze=False)
    for ax in axes.flat[len(problems):]:
        ax.set_visible(False)
    for ax, problem in zip(axes.flat, problems):
        for pipeline in pipelines:
            ok = [r for r in rows if r["problem"] == problem and r["pipeline"] == pipeline and r["status"] == "success"]
            ax.scatter([r["least_distance"] for r in ok], [r["path_length"] for r in ok], label=pipeline, s=18)
        ax.set_title(problem, fontsize=9)
        ax.set_xlabel("least distance (world units)")
        ax.set_ylabel("path length (angle unit)")
    axes.flat[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bench_length_vs_clearance.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(problems) * len(pipelines) / 2), 4))
    data, labels = [], []
    for problem in problems:
        for pipeline in pipelines:
            times = [r["wall_s"] for r in rows if r["problem"] == problem and r["pipeline"] == pipeline]
            if times:
                data.append(times)
                labels.append(f"{problem}\n{pipeline}")
    ax.boxplot(data)
    ax.set_xticks(range(1, len(labels) + 1), labels, rotation=90, fontsize=6)
    ax.set_yscale("log")
    ax.set_ylabel("wall time per run (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bench_wall_time.png"), dpi=110)
    plt.close(fig)


def scaling_plots(benchmark_json, out):
    with open(benchmark_json) as f:
        runs = [b for b in json.load(f)["benchmarks"] if b.get("run_type") == "iteration"]
    for axis, index, filename in (("dof", 0, "scaling_dof.png"), ("mesh", 1, "scaling_mesh.png")):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for kind in ("OneIteration", "FullOptimization"):
            for solver in ("kinsol", "newton"):
                prefix = f"{kind}/{solver}/{axis}/"
                chosen = [b for b in runs if b["name"].startswith(prefix)]
                if len(chosen) < 2:
                    continue
                xs = [int(b["name"][len(prefix):].split("/")[index]) for b in chosen]
                ys = [b["real_time"] for b in chosen]  # milliseconds
                k = slope(xs, ys)
                print(f"{kind} {solver} versus {axis}: time ~ {axis}^{k:.2f} over {min(xs)}..{max(xs)}")
                ax.loglog(xs, ys, "o-", label=f"{kind} {solver} (slope {k:.2f})")
        ax.set_xlabel("degrees of freedom (100 mesh points)" if axis == "dof" else "mesh points (8 DOF)")
        ax.set_ylabel("time (ms)")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, filename), dpi=110)
        plt.close(fig)


def scaling_rows(files, out):
    """Rows of `varplan bench` whose size is in the name: problem chain_N (DOF) or pipeline
    meshN (mesh points). Prints, per size, the median time per solver iteration, optimiser
    time and peak memory, and the fitted exponents; draws scaling_rows.png."""
    rows = [r for r in load_rows(files) if r["status"] == "success" and r.get("iterations")]
    groups = {}
    for r in rows:
        if r["problem"].startswith("chain_"):
            key, size = "DOF (cluttered world)", int(r["problem"].split("_")[1])
        elif r["pipeline"].startswith("mesh"):
            key, size = "mesh points (six-link case)", int(r["pipeline"][4:])
        else:
            continue
        groups.setdefault(key, {}).setdefault(size, []).append(r)
    fig, axes = plt.subplots(1, max(1, len(groups)), figsize=(5.5 * max(1, len(groups)), 4), squeeze=False)
    for ax, (key, sizes) in zip(axes[0], sorted(groups.items())):
        xs = sorted(sizes)
        med = lambda values: sorted(values)[len(values) // 2]
        per_iteration = [med([r["optimizer_s"] / r["iterations"] * 1000 for r in sizes[x]]) for x in xs]
        total = [med([r["optimizer_s"] * 1000 for r in sizes[x]]) for x in xs]
        memory = [med([r["max_rss_mb"] for r in sizes[x]]) for x in xs]
        print(f"{key}:")
        for x, a, b, m in zip(xs, per_iteration, total, memory):
            print(f"  {x:5d}: {a:9.2f} ms per iteration, {b:10.1f} ms optimiser, {m:6.1f} MB peak")
        if len(xs) >= 2:
            print(f"  fitted: per iteration ~ size^{slope(xs, per_iteration):.2f}, optimiser ~ size^{slope(xs, total):.2f}, "
                  f"memory ~ size^{slope(xs, memory):.2f}")
        ax.loglog(xs, per_iteration, "o-", label="per iteration (ms)")
        ax.loglog(xs, total, "s-", label="optimiser (ms)")
        ax.loglog(xs, memory, "^-", label="peak memory (MB)")
        ax.set_xlabel(key)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling_rows.png"), dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--rows", action="append", default=[])
    p.add_argument("--scaling")
    p.add_argument("--scaling-rows", action="append", default=[])
    p.add_argument("--out", required=True)
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.rows:
        bench_plots(load_rows(args.rows), args.out)
    if args.scaling:
        scaling_plots(args.scaling, args.out)
    if args.scaling_rows:
        scaling_rows(args.scaling_rows, args.out)


if __name__ == "__main__":
    main()
