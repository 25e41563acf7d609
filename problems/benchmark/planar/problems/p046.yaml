# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 46, 12 joints, 8 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p046.yaml
world: ../worlds/p046.yaml
angle_unit: deg
start: [-73.3, -2.4, -16.7, -97.1, 13.9, -5.3, -60.6, 16.7, -21.4, 24.8, 84.2, 50.0]
goal: [88.9, 48.0, 72.0, 45.8, 49.5, -18.4, 16.8, 67.1, -109.7, 1.8, -6.5, -38.9]
