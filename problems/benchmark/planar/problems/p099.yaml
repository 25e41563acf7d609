# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 99, 10 joints, 7 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p099.yaml
world: ../worlds/p099.yaml
angle_unit: deg
start: [90.3, 47.8, 44.2, -9.2, 18.0, 80.2, -34.7, -59.0, -3.0, 16.2]
goal: [-111.5, 66.7, -5.8, 50.9, -29.2, -38.4, 46.1, 44.1, -44.7, 15.8]
