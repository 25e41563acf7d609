# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 50, 8 joints, 6 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p050.yaml
world: ../worlds/p050.yaml
angle_unit: deg
start: [-30.0, -11.2, 36.1, 80.9, 0.6, -58.1, 18.9, 58.6]
goal: [134.6, 6.1, 74.9, 20.1, 44.3, 20.2, 51.2, -33.2]
