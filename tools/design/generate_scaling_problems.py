#!/usr/bin/env python3
"""Writes the DOF-scaling problems: planar chains of N links (N = 2 ... 32) of equal length
summing to 45 cm (the six-link case's reach), width 1.5, in the six-link case's five-obstacle
world. Start and goal bend the chain gently (q1 = 60 / -80 degrees, every other joint 30/N or
-30/N degrees), the same shapes for every N.

  tools/design/generate_scaling_problems.py   # writes robots/planar/scaling/, problems/scaling/
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
SIZES = [2, 4, 6, 8, 12, 16, 24, 32]


def main():
    robots = os.path.join(ROOT, "robots", "planar", "scaling")
    problems = os.path.join(ROOT, "problems", "scaling")
    os.makedirs(robots, exist_ok=True)
    os.makedirs(problems, exist_ok=True)
    for n in SIZES:
        length = round(45.0 / n, 6)
        with open(os.path.join(robots, f"chain_{n}.yaml"), "w") as f:
            f.write(f"# Made by tools/design/generate_scaling_problems.py: {n} links of {length} cm.\n")
            f.write("planar_chain:\n  base: [0, 0]\n")
            f.write(f"  link_lengths: [{', '.join([str(length)] * n)}]\n  link_width: 1.5\n")
        start = [60.0] + [round(30.0 / n, 6)] * (n - 1)
        goal = [-80.0] + [round(-30.0 / n, 6)] * (n - 1)
        with open(os.path.join(problems, f"chain_{n}.yaml"), "w") as f:
            f.write(f"# Made by tools/design/generate_scaling_problems.py: the DOF-scaling case with {n} joints.\n")
            f.write("format_version: 1\n")
            f.write(f"robot: ../../robots/planar/scaling/chain_{n}.yaml\n")
            f.write("world: ../../worlds/planar/five_obstacles.yaml\n")
            f.write(f"start: [{', '.join(map(str, start))}]\ngoal: [{', '.join(map(str, goal))}]\n")
            f.write("variational:\n  mesh_points: 200\n")


if __name__ == "__main__":
    main()
