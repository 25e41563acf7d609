# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 19, 2 joints, 4 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p019.yaml
world: ../worlds/p019.yaml
angle_unit: deg
start: [-147.0, 38.0]
goal: [-28.1, 3.0]
