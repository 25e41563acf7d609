# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 69, 8 joints, 7 obstacles, draw 10
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p069.yaml
world: ../worlds/p069.yaml
angle_unit: deg
start: [94.8, 109.1, -7.5, -9.5, 28.2, 10.4, 3.5, -78.2]
goal: [9.3, -40.3, 69.0, -5.8, -8.1, 20.1, -51.9, 61.9]
