# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 115, 6 joints, 8 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p115.yaml
world: ../worlds/p115.yaml
angle_unit: deg
start: [-174.1, 45.5, -17.1, 10.0, -36.2, 95.3]
goal: [-44.9, -9.3, -1.2, -74.0, -17.9, -97.6]
