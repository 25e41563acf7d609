# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 75, 10 joints, 11 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p075.yaml
world: ../worlds/p075.yaml
angle_unit: deg
start: [-173.9, -80.4, 16.1, 41.4, 24.8, 3.6, -8.3, 4.9, -6.9, -0.6]
goal: [130.1, 28.2, 43.7, -72.1, 39.0, 33.8, 14.6, -13.7, -43.7, -40.0]
