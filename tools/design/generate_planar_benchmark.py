#!/usr/bin/env python3
"""A seeded benchmark set of planar problems, with no filter on any planner's success.

Problem i is drawn from random.Random(seed + i) alone: a chain of 2 to 24 joints (reach 50,
random link lengths), 3 to 8 obstacles in the workspace (convex polygons, triangles,
concave L and U shapes, and narrow passages: two long walls a little wider apart than the
links), then start and goal drawn until both are collision-free and the straight
joint-space segment between them collides. Those are properties of the problem, judged with
`varplan check` and the straight-line seed (`plugins.seed=straight_line`, solver none);
no planner is asked to solve anything. The first half of the set is for tuning, the second
for reporting (SPLIT.txt).

  tools/design/generate_planar_benchmark.py --count 120 --seed 1000 --out problems/benchmark/planar
"""
import argparse, json, math, os, random, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DOFS = [2, 3, 4, 5, 6, 8, 10, 12, 14, 16, 20, 24]
REACH = 50.0


def flow(value):
    return json.dumps(value).replace('"', "")


def rotate(points, cx, cy, angle):
    c, s = math.cos(angle), math.sin(angle)
    return [[round(cx + c * x - s * y, 3), round(cy + s * x + c * y, 3)] for x, y in points]


def convex(rng, size):
    """Convex hull of random points in a disc (monotone chain), at least a triangle."""
    while True:
        pts = sorted((size * math.sqrt(rng.random()) * math.cos(a), size * math.sqrt(rng.random()) * math.sin(a))
                     for a in (rng.uniform(0, 2 * math.pi) for _ in range(rng.randint(4, 7))))
        cross = lambda o, a, b: (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
        lower, upper = [], []
        for p in pts:
            while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
                lower.pop()
            lower.append(p)
        for p in reversed(pts):
            while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
                upper.pop()
            upper.append(p)
        hull = lower[:-1] + upper[:-1]
        area = 0.5 * sum(hull[k][0] * hull[(k + 1) % len(hull)][1] - hull[(k + 1) % len(hull)][0] * hull[k][1]
                         for k in range(len(hull)))
        if len(hull) >= 3 and area > 0.05 * size * size:
            return hull


def concave(rng, size):
    s, t = size, size * rng.uniform(0.25, 0.4)
    if rng.random() < 0.5:  # an L
        return [(0, 0), (s, 0), (s, t), (t, t), (t, s), (0, s)]
    return [(0, 0), (s, 0), (s, s), (s - t, s), (s - t, t), (t, t), (t, s), (0, s)]  # a U


def obstacles(rng, width):
    polys = []
    for _ in range(rng.randint(3, 8)):
        radius, angle = rng.uniform(0.3, 1.0) * REACH, rng.uniform(0, 2 * math.pi)
        cx, cy = radius * math.cos(angle), radius * math.sin(angle)
        kind = rng.random()
        if kind < 0.2:  # a narrow passage: two walls along the radius, a gap a little wider than a link
            gap, length, thick = width * rng.uniform(1.6, 3.0), rng.uniform(0.15, 0.3) * REACH, 1.5
            for side in (-1, 1):
                off = side * (gap / 2 + thick / 2)
                box = [(-length / 2, off - thick / 2), (length / 2, off - thick / 2), (length / 2, off + thick / 2),
                       (-length / 2, off + thick / 2)]
                polys.append(rotate(box, cx, cy, angle))
            continue
        size = rng.uniform(0.06, 0.18) * REACH
        shape = concave(rng, size) if kind < 0.45 else convex(rng, size)
        poly = rotate([(x - size / 2, y - size / 2) for x, y in shape], cx, cy, rng.uniform(0, 2 * math.pi))
        if min(math.hypot(x, y) for x, y in poly) > 0.15 * REACH:  # the base stays free
            polys.append(poly)
    return polys


def chain(rng, dof):
    raw = [rng.uniform(0.6, 1.4) for _ in range(dof)]
    lengths = [round(REACH * r / sum(raw), 3) for r in raw]
    width = round(min(2.0, 0.4 * min(lengths)), 3)
    return {"link_lengths": lengths, "link_width": width,
            "joint_limits": [[-180, 180]] + [[-150, 150]] * (dof - 1)}


def configuration(rng, dof):
    """The first joint anywhere; the others near straight (a folded chain mostly collides)."""
    q = [round(rng.uniform(-180, 180), 1)]
    q += [round(max(-150, min(150, rng.gauss(0, 45))), 1) for _ in range(dof - 1)]
    return q


def write(out, name, robot, world, start, goal, note):
    for sub in ("robots", "worlds", "problems"):
        os.makedirs(os.path.join(out, sub), exist_ok=True)
    with open(os.path.join(out, "robots", name + ".yaml"), "w") as f:
        f.write(f"# {note}\nplanar_chain:\n  base: [0, 0]\n  link_lengths: {flow(robot['link_lengths'])}\n"
                f"  link_width: {robot['link_width']}\n  joint_limits: {flow(robot['joint_limits'])}\n")
    with open(os.path.join(out, "worlds", name + ".yaml"), "w") as f:
        f.write(f"# {note}\npolygons:\n" + "".join(f"  - {flow(p)}\n" for p in world)
                + f"bounds: {flow([-1.2 * REACH, -1.2 * REACH, 1.2 * REACH, 1.2 * REACH])}\n")
    path = os.path.join(out, "problems", name + ".yaml")
    with open(path, "w") as f:
        f.write(f"# {note}\n# Start and goal are clear; the straight joint-space segment between them collides.\n"
                f"format_version: 1\nrobot: ../robots/{name}.yaml\nworld: ../worlds/{name}.yaml\nangle_unit: deg\n"
                f"start: {flow(start)}\ngoal: {flow(goal)}\n")
    return path


def clear(varplan, path):
    return subprocess.run([varplan, "check", path], capture_output=True).returncode == 0


def straight_collides(varplan, path):
    done = subprocess.run([varplan, "plan", path, "--quiet", "--set", "plugins.seed=straight_line",
                           "--set", "plugins.solver=none"], capture_output=True)
    return done.returncode == 1


def draw(varplan, out, name, rng, note):
    dof = rng.choice(DOFS)
    robot = chain(rng, dof)
    world = obstacles(rng, robot["link_width"])
    for attempt in range(2000):
        path = write(out, name, robot, world, configuration(rng, dof), configuration(rng, dof),
                     f"{note}, {dof} joints, {len(world)} obstacles, draw {attempt}")
        if clear(varplan, path) and straight_collides(varplan, path):
            return dof, len(world)
    world = obstacles(rng, robot["link_width"])  # a world where no such pair was found: redraw it
    return draw(varplan, out, name, rng, note + " (world redrawn)")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", default=os.path.join(ROOT, "build/release/bin/varplan"))
    p.add_argument("--count", type=int, default=120)
    p.add_argument("--seed", type=int, default=1000)
    p.add_argument("--out", default=os.path.join(ROOT, "problems/benchmark/planar"))
    args = p.parse_args()
    split = []
    for i in range(args.count):
        name = f"p{i:03d}"
        note = f"Made by tools/design/generate_planar_benchmark.py --seed {args.seed}: problem {i}"
        dof, count = draw(args.varplan, args.out, name, random.Random(args.seed + i), note)
        part = "tune" if i < args.count // 2 else "report"
        split.append(f"{name} {part} {dof} joints {count} obstacles")
        print(split[-1], flush=True)
    with open(os.path.join(args.out, "SPLIT.txt"), "w") as f:
        f.write(f"# problem, half (tune: choose defaults on these; report: measure on these), size\n")
        f.write("\n".join(split) + "\n")


if __name__ == "__main__":
    sys.exit(main())
