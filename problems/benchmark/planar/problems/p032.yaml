# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 32, 10 joints, 9 obstacles, draw 5
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p032.yaml
world: ../worlds/p032.yaml
angle_unit: deg
start: [-36.1, -115.3, -55.2, -38.5, 10.6, -6.7, -34.9, 31.6, 99.1, -20.3]
goal: [80.0, 18.8, 65.8, 16.0, 8.6, -16.1, 56.9, 45.1, -5.7, 20.7]
