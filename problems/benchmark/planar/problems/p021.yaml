# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 21, 14 joints, 5 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p021.yaml
world: ../worlds/p021.yaml
angle_unit: deg
start: [118.6, 40.2, -72.8, 68.3, -16.2, 8.4, -2.8, -18.0, 8.1, -57.2, 43.1, -8.6, 16.1, 41.5]
goal: [-107.1, 18.7, -23.9, -39.9, 97.9, 13.7, 54.0, 51.0, -47.0, -39.6, 65.0, 57.1, -23.0, -5.9]
