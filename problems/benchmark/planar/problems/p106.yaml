# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 106, 12 joints, 10 obstacles, draw 11
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p106.yaml
world: ../worlds/p106.yaml
angle_unit: deg
start: [-91.7, 16.6, -51.0, 54.6, 20.9, 42.5, 2.2, -42.7, 17.6, 63.0, 42.4, -37.7]
goal: [50.9, 23.7, -7.8, -24.4, -15.5, 4.2, -2.5, -31.7, 0.4, 63.8, -102.6, -58.1]
