# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 62, 3 joints, 10 obstacles, draw 5
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p062.yaml
world: ../worlds/p062.yaml
angle_unit: deg
start: [101.9, -18.5, 48.7]
goal: [164.7, 9.6, 57.8]
