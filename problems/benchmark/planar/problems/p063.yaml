# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 63, 5 joints, 7 obstacles, draw 7
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p063.yaml
world: ../worlds/p063.yaml
angle_unit: deg
start: [82.0, -5.3, -37.2, 41.3, 20.0]
goal: [37.6, -107.9, 51.2, -96.5, -35.2]
