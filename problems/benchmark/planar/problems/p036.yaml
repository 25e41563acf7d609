# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 36, 10 joints, 6 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p036.yaml
world: ../worlds/p036.yaml
angle_unit: deg
start: [65.0, -33.3, 39.8, 41.0, -31.2, 57.5, -44.7, 23.5, -7.1, -58.1]
goal: [179.1, -48.8, 57.4, 17.4, -15.1, 32.1, 16.4, 70.2, -53.0, -39.8]
