# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 64, 5 joints, 11 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p064.yaml
world: ../worlds/p064.yaml
angle_unit: deg
start: [-80.3, 8.9, 14.1, 7.7, -23.0]
goal: [-55.4, -0.1, -63.6, -62.0, -52.7]
