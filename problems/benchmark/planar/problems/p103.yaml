# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 103, 10 joints, 9 obstacles, draw 11
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p103.yaml
world: ../worlds/p103.yaml
angle_unit: deg
start: [-132.3, -7.1, -2.5, -58.3, -75.9, 71.4, -39.0, -21.5, -50.3, -35.8]
goal: [78.6, 5.4, -18.7, 80.8, 26.8, 57.4, 21.4, -15.0, -12.2, 84.6]
