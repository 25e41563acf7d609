# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 108, 5 joints, 10 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p108.yaml
world: ../worlds/p108.yaml
angle_unit: deg
start: [7.5, -3.6, -80.6, -67.3, -15.0]
goal: [-132.9, 3.5, -7.8, -23.7, -23.1]
