# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 42, 5 joints, 7 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p042.yaml
world: ../worlds/p042.yaml
angle_unit: deg
start: [-92.9, -26.8, 42.2, -36.5, 16.9]
goal: [-84.8, -12.5, 88.0, 14.3, 21.5]
