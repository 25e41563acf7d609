# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 33, 20 joints, 7 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p033.yaml
world: ../worlds/p033.yaml
angle_unit: deg
start: [-36.3, 80.7, -67.5, 21.9, 37.8, 16.4, -70.9, 6.9, 93.2, -9.6, -17.7, -2.4, -12.7, 30.4, 8.1, -12.3, -21.7, -9.7, 0.4, -12.0]
goal: [-123.9, -10.5, 17.0, -15.3, -8.1, 59.1, 37.5, 24.9, 12.3, 29.5, 42.8, -40.7, -28.4, -20.7, -23.3, 34.6, -54.0, 30.7, 5.6, -64.4]
