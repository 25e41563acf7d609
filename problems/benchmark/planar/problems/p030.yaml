# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 30, 2 joints, 8 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p030.yaml
world: ../worlds/p030.yaml
angle_unit: deg
start: [-27.7, 4.3]
goal: [-139.4, 34.0]
