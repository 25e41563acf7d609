# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 23, 12 joints, 8 obstacles, draw 5
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p023.yaml
world: ../worlds/p023.yaml
angle_unit: deg
start: [60.5, 13.5, -72.1, 26.5, 33.2, 69.6, -14.1, -42.7, 30.4, 49.3, -91.5, 29.8]
goal: [-82.3, 52.0, -1.1, 109.2, -54.5, -2.2, -75.0, 1.5, 7.5, -1.7, -92.9, -10.6]
