# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 12, 8 joints, 6 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p012.yaml
world: ../worlds/p012.yaml
angle_unit: deg
start: [65.1, 22.0, -8.6, 11.4, 3.9, 17.8, 24.2, -5.8]
goal: [63.4, 88.2, 47.4, -31.2, 7.0, 0.1, 7.8, -30.6]
