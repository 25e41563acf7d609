# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 95, 5 joints, 9 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p095.yaml
world: ../worlds/p095.yaml
angle_unit: deg
start: [-55.1, -76.9, -34.7, 0.6, -37.5]
goal: [-149.1, -32.8, 2.9, -42.9, 3.7]
