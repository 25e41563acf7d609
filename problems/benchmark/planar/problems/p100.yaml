# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 100, 2 joints, 9 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p100.yaml
world: ../worlds/p100.yaml
angle_unit: deg
start: [147.4, 32.0]
goal: [-157.2, -7.8]
