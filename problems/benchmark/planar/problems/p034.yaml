# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 34, 2 joints, 6 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p034.yaml
world: ../worlds/p034.yaml
angle_unit: deg
start: [-155.6, -24.2]
goal: [176.2, 3.0]
