# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 86, 16 joints, 4 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p086.yaml
world: ../worlds/p086.yaml
angle_unit: deg
start: [140.8, -7.3, 62.3, 37.1, -17.0, 1.9, -7.1, 46.7, 22.8, 100.2, -41.4, 55.5, 5.6, -17.2, -51.6, -2.6]
goal: [-90.6, -39.2, -25.3, 44.3, 32.4, 59.5, -20.5, -33.9, -59.3, -9.3, -74.8, 20.4, -32.7, -27.0, -54.8, 27.8]
