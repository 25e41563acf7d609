# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 60, 5 joints, 8 obstacles, draw 10
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p060.yaml
world: ../worlds/p060.yaml
angle_unit: deg
start: [-177.0, -72.3, 41.4, -52.2, 55.0]
goal: [-74.0, 22.3, 71.6, -42.1, -22.0]
