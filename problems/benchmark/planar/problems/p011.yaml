# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 11, 8 joints, 10 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p011.yaml
world: ../worlds/p011.yaml
angle_unit: deg
start: [-89.7, -4.3, -43.2, -32.8, -22.2, 12.8, -31.4, 42.2]
goal: [115.2, 43.8, -1.7, -17.6, 8.1, -91.9, 7.0, -52.4]
