# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 47, 3 joints, 6 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p047.yaml
world: ../worlds/p047.yaml
angle_unit: deg
start: [-23.2, -47.8, 15.6]
goal: [172.1, 8.2, -6.7]
