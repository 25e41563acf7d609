# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 85, 20 joints, 6 obstacles, draw 5
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p085.yaml
world: ../worlds/p085.yaml
angle_unit: deg
start: [-90.9, 11.7, -9.7, -27.1, -34.3, -55.7, -20.1, 22.2, 38.7, -50.4, 38.6, 30.1, 13.3, 24.1, 21.3, -39.3, 46.7, 55.9, 34.8, -54.4]
goal: [-101.7, 47.4, 54.3, 19.7, 60.4, -30.1, -41.7, -59.6, 2.4, -37.2, -1.5, -28.6, 24.1, 32.7, 55.5, 45.2, -8.6, -41.7, 20.7, 36.1]
