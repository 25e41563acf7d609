#!/usr/bin/env python3
"""Designs a planar case of the paper's character, reproducibly from a seed.

Draws obstacles (convex quadrilaterals, triangles, and one concave L every third)
within the arm's reach and a start and goal, and keeps the first draw where start
and goal are clear, the straight joint-space segment collides (a detour is needed),
and SBL finds a path with seeds 1 to 3. Candidates are judged by the varplan binary.

  generate_planar_case.py --varplan build/release/bin/varplan --name six_link \
      --links 10 9 8 7 6 5 --obstacles 5 --seed 1 --out-dir .
"""
import argparse, json, math, os, random, subprocess, sys, tempfile


def polygon(rng, cx, cy, size, concave):
    if concave:  # an L shape
        s = size
        pts = [(0, 0), (s, 0), (s, s / 3), (s / 3, s / 3), (s / 3, s), (0, s)]
    elif rng.random() < 0.5:
        pts = [(0, 0), (size, 0), (size * rng.uniform(0.3, 0.7), size * rng.uniform(0.7, 1.1))]
    else:
        w, h = size * rng.uniform(0.5, 1.0), size * rng.uniform(0.5, 1.0)
        pts = [(0, 0), (w, 0), (w, h), (0, h)]
    a = rng.uniform(0, 2 * math.pi)
    c, s = math.cos(a), math.sin(a)
    return [[round(cx + c * x - s * y, 2), round(cy + s * x + c * y, 2)] for x, y in pts]


def run(varplan, problem, *sets):
    cmd = [varplan, "plan", problem, "--quiet"] + [a for s in sets for a in ("--set", s)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    try:
        return out.returncode, json.loads(out.stdout)
    except json.JSONDecodeError:
        return out.returncode, {}


def flow(value):
    return json.dumps(value).replace('"', "")


def write_case(args, robot, world, start, goal, attempt):
    chain = robot["planar_chain"]
    made = f"# Made by tools/design/generate_planar_case.py --seed {args.seed} (draw {attempt}).\n"
    with open(os.path.join(args.root, "robots/planar", args.robot_name + ".yaml"), "w") as f:
        f.write(f"# {len(chain['link_lengths'])}-DOF planar chain, links {flow(chain['link_lengths'])}, width 2.\n")
        f.write("planar_chain:\n  base: [0, 0]\n")
        f.write(f"  link_lengths: {flow(chain['link_lengths'])}\n  link_width: 2\n")
        f.write(f"  joint_limits: {flow(chain['joint_limits'])}\n")
    if world:
        with open(os.path.join(args.root, "worlds/planar", args.world_name + ".yaml"), "w") as f:
            f.write(made + "polygons:\n")
            for poly in world["polygons"]:
                f.write(f"  - {flow(poly)}\n")
            f.write(f"bounds: {flow(world['bounds'])}\n")
    with open(os.path.join(args.root, "problems/planar", args.name + ".yaml"), "w") as f:
        f.write(made)
        if args.note:
            f.write(f"# {args.note}\n")
        f.write("# Start and goal are clear; the straight joint-space segment between them collides.\n")
        f.write(f"format_version: 1\nrobot: ../../robots/planar/{args.robot_name}.yaml\n")
        f.write(f"world: ../../worlds/planar/{args.world_name}.yaml\nangle_unit: deg\n")
        f.write(f"start: {flow(start)}\ngoal: {flow(goal)}\n")
        f.write("plugins:\n  seed: sbl\n  solver: kinsol\n")
        f.write(f"seed_planner:\n  rng_seed: 1\n  time_limit: 30\n  sbl:\n    max_milestones: 20000\n    rho: {flow(args.rho)}\n")
        f.write("variational:\n  # Fine enough that no mesh segment sweeps the arm past the short reach of the\n"
                "  # potential (about 0.8 cm for c1 = 1e30, d0 = 0.1) between its midpoints.\n  mesh_points: 200\n")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--varplan", required=True)
    p.add_argument("--name", required=True)
    p.add_argument("--links", type=float, nargs="+", required=True)
    p.add_argument("--obstacles", type=int, required=True)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--rho", type=float, default=30)
    p.add_argument("--robot-name", required=True, help="file stem under robots/planar")
    p.add_argument("--world-name", required=True, help="file stem under worlds/planar")
    p.add_argument("--root", default=".", help="the varplan source tree")
    p.add_argument("--note", default="", help="a comment for the problem file")
    p.add_argument("--world", help="reuse this world file instead of drawing one")
    args = p.parse_args()
    rng = random.Random(args.seed)
    reach = sum(args.links)
    n = len(args.links)
    limits = [[-180, 180]] + [[-150, 150]] * (n - 1)
    robot = {"planar_chain": {"base": [0, 0], "link_lengths": args.links, "link_width": 2, "joint_limits": limits}}
    tmp = tempfile.mkdtemp()
    robot_file = os.path.join(tmp, "robot.yaml")
    with open(robot_file, "w") as f:
        json.dump(robot, f)
    for attempt in range(2000):
        world_file = os.path.abspath(args.world) if args.world else None
        if not world_file:
            polys = []
            for k in range(args.obstacles):
                r = rng.uniform(0.35, 0.85) * reach
                t = rng.uniform(0, 2 * math.pi)
                polys.append(polygon(rng, r * math.cos(t), r * math.sin(t), rng.uniform(0.08, 0.2) * reach, k % 3 == 2))
            world = {"polygons": polys, "bounds": [-1.2 * reach, -1.2 * reach, 1.2 * reach, 1.2 * reach]}
            world_file = os.path.join(tmp, "world.yaml")
            with open(world_file, "w") as f:
                json.dump(world, f)
        q1 = rng.uniform(-150, 150)
        start = [round(q1, 1)] + [round(rng.uniform(-40, 40), 1) for _ in range(n - 1)]
        goal = [round(q1 + rng.choice([-1, 1]) * rng.uniform(90, 170), 1)] + [round(rng.uniform(-40, 40), 1) for _ in range(n - 1)]
        goal[0] = max(-179, min(179, goal[0]))
        problem = {"format_version": 1, "robot": robot_file, "world": world_file, "start": start, "goal": goal,
                   "plugins": {"seed": "straight_line", "solver": "none"},
                   "seed_planner": {"time_limit": 10, "sbl": {"max_milestones": 20000, "rho": args.rho}}}
        problem_file = os.path.join(tmp, "problem.yaml")
        with open(problem_file, "w") as f:
            json.dump(problem, f)
        code, result = run(args.varplan, problem_file)
        if code != 1 or result.get("status") != "no_seed":
            continue  # start/goal invalid, or the straight line is free
        if all(run(args.varplan, problem_file, "plugins.seed=sbl", f"seed_planner.rng_seed={s}")[0] == 0 for s in (1, 2, 3)):
            write_case(args, robot, None if args.world else world, start, goal, attempt)
            return 0
    print("no case found", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
