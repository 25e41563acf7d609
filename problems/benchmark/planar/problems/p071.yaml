# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 71, 3 joints, 9 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p071.yaml
world: ../worlds/p071.yaml
angle_unit: deg
start: [-133.6, 36.8, -90.7]
goal: [-18.2, -47.1, -5.5]
