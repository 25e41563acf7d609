# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 53, 8 joints, 7 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p053.yaml
world: ../worlds/p053.yaml
angle_unit: deg
start: [-167.0, -48.1, 1.3, 14.5, 55.8, 2.3, 46.6, -38.4]
goal: [-7.7, 47.5, -12.5, 35.6, 64.6, -56.5, -43.7, 61.6]
