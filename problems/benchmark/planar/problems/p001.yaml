# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 1, 2 joints, 5 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p001.yaml
world: ../worlds/p001.yaml
angle_unit: deg
start: [-36.1, 11.9]
goal: [-103.9, 16.2]
