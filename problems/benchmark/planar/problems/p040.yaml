# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 40, 6 joints, 5 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p040.yaml
world: ../worlds/p040.yaml
angle_unit: deg
start: [77.8, -21.7, -29.3, -84.4, -25.5, 8.1]
goal: [86.8, 65.8, 43.1, -26.0, -22.9, 2.4]
