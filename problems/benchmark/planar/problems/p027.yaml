# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 27, 2 joints, 7 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p027.yaml
world: ../worlds/p027.yaml
angle_unit: deg
start: [71.0, 16.1]
goal: [-4.9, -24.6]
