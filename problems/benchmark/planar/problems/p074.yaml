# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 74, 20 joints, 6 obstacles, draw 8
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p074.yaml
world: ../worlds/p074.yaml
angle_unit: deg
start: [159.9, -49.4, -54.1, 43.2, -50.7, -32.6, -52.3, 8.4, 17.9, -38.4, 41.4, -113.6, -29.7, -87.8, 67.5, 77.9, -7.1, -32.9, -1.0, 49.0]
goal: [102.1, -40.8, 22.9, 42.8, -79.5, 32.7, -6.9, 3.6, 43.9, -57.5, 32.3, 18.0, 37.6, -37.8, 10.6, -52.4, 47.4, -3.3, 104.3, 50.6]
