# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 4, 10 joints, 10 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p004.yaml
world: ../worlds/p004.yaml
angle_unit: deg
start: [97.1, -26.8, 22.1, 35.2, -5.6, 22.4, -49.4, 15.1, 31.0, 12.4]
goal: [-166.3, 122.1, -10.7, 16.7, -17.6, 4.1, 17.8, 20.8, 7.9, 53.4]
