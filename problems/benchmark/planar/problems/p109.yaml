# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 109, 10 joints, 6 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p109.yaml
world: ../worlds/p109.yaml
angle_unit: deg
start: [106.1, 45.2, 36.1, 98.4, -12.9, -54.0, -10.8, 24.6, 29.5, -4.5]
goal: [-166.1, -4.4, 32.0, -16.6, 79.1, 26.2, 26.8, 4.4, -35.9, 12.9]
