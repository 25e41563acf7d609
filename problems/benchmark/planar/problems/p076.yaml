# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 76, 8 joints, 6 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p076.yaml
world: ../worlds/p076.yaml
angle_unit: deg
start: [-169.8, 41.2, 18.1, -34.5, -98.1, 2.4, -40.8, -5.6]
goal: [99.2, 57.4, -57.5, 70.5, -63.0, 14.3, 38.0, 31.6]
