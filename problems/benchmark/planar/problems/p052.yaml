# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 52, 4 joints, 6 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p052.yaml
world: ../worlds/p052.yaml
angle_unit: deg
start: [31.1, -37.7, -4.2, 64.3]
goal: [94.7, -45.1, 13.3, -8.0]
