# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 54, 3 joints, 7 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p054.yaml
world: ../worlds/p054.yaml
angle_unit: deg
start: [149.4, -1.4, -45.8]
goal: [-82.1, -1.7, 70.4]
