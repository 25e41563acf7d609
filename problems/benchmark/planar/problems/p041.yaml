# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 41, 12 joints, 7 obstacles, draw 8
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p041.yaml
world: ../worlds/p041.yaml
angle_unit: deg
start: [108.9, -6.7, 71.9, 6.1, -7.1, -16.9, -15.6, -44.5, -5.8, -34.1, -6.4, 16.4]
goal: [-177.6, -5.2, -55.2, -12.4, 29.6, -128.0, -17.1, 24.9, 28.9, -2.0, -14.0, 59.2]
