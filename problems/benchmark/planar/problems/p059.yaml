# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 59, 2 joints, 10 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p059.yaml
world: ../worlds/p059.yaml
angle_unit: deg
start: [58.8, -29.0]
goal: [87.8, 21.7]
