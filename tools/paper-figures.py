#!/usr/bin/python3
"""Figures of the paper's kind for planar varplan problems, from the JSON of
`varplan plan --history --profile`, drawn with matplotlib (Debian's python3-matplotlib):

  <case>_workspace.png  obstacles, end-effector paths of the SBL seed and the optimised
                        path, and the robot at poses along the optimised path (Figs. 1a, 2a-b)
  <case>_cspace.png     2-DOF only: C-obstacles sampled on a grid and both paths (Figs. 1b, 1d)
  <case>_clearance.png  the distance to obstacles along both paths (Figs. 2c-6b)
  <case>_steps.png      the end-effector path over the relaxation iterations (Figs. 2d, 3d)
  <case>_animation.svg  the arm moving along the optimised path (SVG/SMIL)

It also checks every optimised path independently of varplan's own checker: its own
forward kinematics and polygon overlap test, sampled so that no joint moves more than
0.05 degree between samples. Used by tools/reproduce-paper --figures DIR.

  tools/paper-figures.py --varplan build/release/bin/varplan --out docs/figures PROBLEM.yaml ...
"""
import argparse, json, math, os, subprocess, sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

POSES = 7  # robot poses drawn along the optimised path


def load_case(problem_file):
    with open(problem_file) as f:
        problem = yaml.safe_load(f)
    folder = os.path.dirname(problem_file)
    with open(os.path.join(folder, problem["robot"])) as f:
        chain = yaml.safe_load(f)["planar_chain"]
    with open(os.path.join(folder, problem["world"])) as f:
        world = yaml.safe_load(f) or {}
    scale = math.pi / 180 if problem.get("angle_unit", "deg") == "deg" else 1.0
    return problem, chain, world, scale


def links(chain, q, scale):
    """Rectangles of every link at q (problem units), by forward kinematics."""
    x, y = chain.get("base", [0, 0])
    angle, out, h = 0.0, [], chain.get("link_width", 2) / 2
    for length, value in zip(chain["link_lengths"], q):
        angle += value * scale
        c, s = math.cos(angle), math.sin(angle)
        tx, ty = x + length * c, y + length * s
        out.append([(x + h * s, y - h * c), (tx + h * s, ty - h * c), (tx - h * s, ty + h * c), (x - h * s, y + h * c)])
        x, y = tx, ty
    return out


def tip(chain, q, scale):
    r = links(chain, q, scale)[-1]
    return ((r[1][0] + r[2][0]) / 2, (r[1][1] + r[2][1]) / 2)


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def segments_meet(a, b, c, d):
    d1, d2, d3, d4 = cross(c, d, a), cross(c, d, b), cross(a, b, c), cross(a, b, d)
    if ((d1 > 0) != (d2 > 0) or d1 == 0 or d2 == 0) and ((d3 > 0) != (d4 > 0) or d3 == 0 or d4 == 0):
        return (min(a[0], b[0]) <= max(c[0], d[0]) and min(c[0], d[0]) <= max(a[0], b[0]) and
                min(a[1], b[1]) <= max(c[1], d[1]) and min(c[1], d[1]) <= max(a[1], b[1]))
    return False


def inside(p, poly):
    result = False
    j = len(poly) - 1
    for i in range(len(poly)):
        (xi, yi), (xj, yj) = poly[i], poly[j]
        if (yi > p[1]) != (yj > p[1]) and p[0] < (xj - xi) * (p[1] - yi) / (yj - yi) + xi:
            result = not result
        j = i
    return result


def overlap(a, b):
    for i in range(len(a)):
        for j in range(len(b)):
            if segments_meet(a[i], a[(i + 1) % len(a)], b[j], b[(j + 1) % len(b)]):
                return True
    return inside(a[0], b) or inside(b[0], a)


def collides(chain, world, q, scale):
    rects = links(chain, q, scale)
    bounds = world.get("bounds")
    for i, r in enumerate(rects):
        if any(overlap(r, poly) for poly in world.get("polygons", [])):
            return True
        if bounds and any(not (bounds[0] < x < bounds[2] and bounds[1] < y < bounds[3]) for x, y in r):
            return True
        if any(overlap(r, rects[j]) for j in range(i + 2, len(rects))):
            return True
    return False


def dense_collision(chain, world, path, scale, step_deg=0.05):
    step = step_deg * math.pi / 180 / scale
    for a, b in zip(path, path[1:]):
        n = max(1, math.ceil(max(abs(x - y) for x, y in zip(a, b)) / step))
        for k in range(n + 1):
            q = [x + (y - x) * k / n for x, y in zip(a, b)]
            if collides(chain, world, q, scale):
                return q
    return None


def save(fig, out, filename):
    fig.savefig(os.path.join(out, filename), dpi=90, bbox_inches="tight")
    plt.close(fig)


def draw_world(ax, world):
    for poly in world.get("polygons", []):
        ax.fill(*zip(*poly), color="0.55", zorder=1)
    b = world.get("bounds")
    if b:
        ax.plot([b[0], b[2], b[2], b[0], b[0]], [b[1], b[1], b[3], b[3], b[1]], color="k", lw=1)
    ax.set_aspect("equal")


def figures(name, result, chain, world, scale, out):
    seed, path = result["seed_path"], result["path"]
    fig, ax = plt.subplots(figsize=(6, 6))
    draw_world(ax, world)
    for k in range(POSES):
        q = path[(len(path) - 1) * k // (POSES - 1)]
        for r in links(chain, q, scale):
            ax.fill(*zip(*r), color="tab:blue", alpha=0.18, zorder=2)
    ax.plot(*zip(*[tip(chain, q, scale) for q in seed]), "--", color="tab:red", label="SBL seed")
    ax.plot(*zip(*[tip(chain, q, scale) for q in path]), color="tab:green", lw=2, label="optimised")
    ax.set_title(f"{name}: end-effector paths")
    ax.legend(loc="lower left", fontsize=8)
    save(fig, out, f"{name}_workspace.png")

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot([k / (len(seed) - 1) for k in range(len(seed))], result["seed_path_clearance"], "--", color="tab:red",
            label="SBL seed")
    ax.plot([k / (len(path) - 1) for k in range(len(path))], result["path_clearance"], color="tab:green",
            label="optimised")
    ax.set_xlabel("u")
    ax.set_ylabel("least distance")
    ax.set_title(f"{name}: clearance along the path (at path points)")
    ax.legend(fontsize=8)
    save(fig, out, f"{name}_clearance.png")

    history = (result.get("optimized") or {}).get("history") or []
    fig, ax = plt.subplots(figsize=(6, 6))
    draw_world(ax, world)
    ax.plot(*zip(*[tip(chain, q, scale) for q in seed]), "--", color="tab:red", label="SBL seed")
    cmap = plt.get_cmap("viridis")
    for k, step in enumerate(history):
        ax.plot(*zip(*[tip(chain, q, scale) for q in step]), color=cmap(k / max(1, len(history) - 1)), lw=1)
    ax.set_title(f"{name}: end-effector path over {len(history)} recorded iterations")
    save(fig, out, f"{name}_steps.png")

    if len(chain["link_lengths"]) == 2:
        limits = chain.get("joint_limits", [[-180, 180], [-180, 180]])
        n = 120
        grid = [[1.0 if collides(chain, world, [limits[0][0] + (limits[0][1] - limits[0][0]) * i / (n - 1),
                                               limits[1][0] + (limits[1][1] - limits[1][0]) * j / (n - 1)], math.pi / 180)
                 else 0.0 for i in range(n)] for j in range(n)]
        fig, ax = plt.subplots(figsize=(5, 5))
        ax.imshow(grid, origin="lower", cmap="Greys", alpha=0.6,
                  extent=[limits[0][0], limits[0][1], limits[1][0], limits[1][1]], aspect="auto")
        to_deg = scale * 180 / math.pi
        ax.plot([q[0] * to_deg for q in seed], [q[1] * to_deg for q in seed], "--", color="tab:red", label="SBL seed")
        ax.plot([q[0] * to_deg for q in path], [q[1] * to_deg for q in path], color="tab:green", lw=2, label="optimised")
        ax.set_xlabel("q1 (deg)")
        ax.set_ylabel("q2 (deg)")
        ax.set_title(f"{name}: C-space (grey: C-obstacles, {n}x{n} grid)")
        ax.legend(fontsize=8)
        save(fig, out, f"{name}_cspace.png")

    frames = [path[(len(path) - 1) * k // 59] for k in range(60)]
    xs = [p[0] for poly in world.get("polygons", []) for p in poly]
    ys = [p[1] for poly in world.get("polygons", []) for p in poly]
    reach = sum(chain["link_lengths"]) + 2
    lo, hi = min(xs + [-reach]), max(xs + [reach])
    bot, top = min(ys + [-reach]), max(ys + [reach])
    w, h = hi - lo, top - bot
    sx = 600 / max(w, h)
    pt = lambda p: f"{(p[0] - lo) * sx:.1f},{(top - p[1]) * sx:.1f}"
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w * sx:.0f}" height="{h * sx:.0f}">',
           '<rect width="100%" height="100%" fill="white"/>']
    svg += [f'<polygon points="{" ".join(pt(p) for p in poly)}" fill="#888"/>' for poly in world.get("polygons", [])]
    for i in range(len(chain["link_lengths"])):
        values = ";".join(" ".join(pt(p) for p in links(chain, q, scale)[i]) for q in frames)
        svg.append(f'<polygon fill="#4a90d9" fill-opacity="0.6" stroke="#1f5fa8">'
                   f'<animate attributeName="points" dur="6s" repeatCount="indefinite" values="{values}"/></polygon>')
    svg.append("</svg>")
    with open(os.path.join(out, f"{name}_animation.svg"), "w") as f:
        f.write("\n".join(svg) + "\n")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--seed", type=int, default=1, help="the SBL seed whose plan is drawn")
    p.add_argument("--check-seeds", type=int, default=1, help="check the paths of seeds 1..N independently")
    p.add_argument("problems", nargs="+")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    failures = 0
    for problem_file in args.problems:
        name = os.path.basename(problem_file).removesuffix(".yaml")
        _, chain, world, scale = load_case(problem_file)
        drawn = None
        for seed in sorted(set(range(1, args.check_seeds + 1)) | {args.seed}):
            out = subprocess.run([args.varplan, "plan", problem_file, "--quiet", "--history", "--profile", "--set",
                                  f"seed_planner.rng_seed={seed}"], capture_output=True, text=True)
            result = json.loads(out.stdout)
            if result["status"] != "success":
                print(f"{name} seed {seed}: {result['status']}", file=sys.stderr)
                failures += 1
                continue
            hit = dense_collision(chain, world, result["path"], scale)
            print(f"{name} seed {seed}: independent dense check of the returned path: "
                  f"{'COLLIDES at ' + str(hit) if hit else 'free'}")
            failures += hit is not None
            if seed == args.seed:
                drawn = result
        if drawn:
            figures(name, drawn, chain, world, scale, args.out)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
