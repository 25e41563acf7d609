# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 16, 8 joints, 8 obstacles, draw 7
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p016.yaml
world: ../worlds/p016.yaml
angle_unit: deg
start: [70.5, -37.6, -76.3, 27.5, -16.9, 42.3, 23.9, -13.6]
goal: [111.3, -14.4, -38.8, 15.0, 45.2, 5.1, 39.1, 46.2]
