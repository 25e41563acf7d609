# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 43, 16 joints, 6 obstacles, draw 11
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p043.yaml
world: ../worlds/p043.yaml
angle_unit: deg
start: [-100.4, 36.1, 2.7, 55.9, 72.1, 61.4, -30.9, 15.5, -64.4, 36.9, -15.6, -39.3, 23.0, -33.4, -4.7, -23.9]
goal: [-148.6, -16.2, 4.6, -6.4, -22.5, -14.5, 19.9, 76.7, 2.5, 0.8, -15.1, 15.2, 55.5, 15.7, -0.1, 66.1]
