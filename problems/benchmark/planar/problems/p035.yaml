# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 35, 20 joints, 4 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p035.yaml
world: ../worlds/p035.yaml
angle_unit: deg
start: [115.3, -6.6, -36.4, 28.1, 8.9, 55.5, 73.5, 47.7, -65.9, -49.9, 8.4, -100.0, 54.3, -60.4, 33.7, 27.2, 43.2, -18.9, 47.7, 34.8]
goal: [46.5, -56.0, -39.5, -17.0, -90.2, 32.8, 7.9, 16.3, -85.5, 111.0, -14.3, -27.6, -28.6, 46.2, -14.4, 49.9, 29.7, -69.0, -17.6, -0.6]
