# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 98, 4 joints, 8 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p098.yaml
world: ../worlds/p098.yaml
angle_unit: deg
start: [-86.9, 8.7, 36.9, 8.3]
goal: [124.4, 25.2, -49.8, 26.3]
