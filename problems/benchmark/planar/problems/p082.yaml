# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 82, 5 joints, 3 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p082.yaml
world: ../worlds/p082.yaml
angle_unit: deg
start: [28.3, 66.1, 43.6, -44.3, -7.9]
goal: [-165.1, -4.3, -42.2, 19.3, -61.7]
