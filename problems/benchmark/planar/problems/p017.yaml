# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 17, 12 joints, 9 obstacles, draw 9
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p017.yaml
world: ../worlds/p017.yaml
angle_unit: deg
start: [33.0, -9.9, 1.5, 34.0, 26.1, -57.9, -28.6, 63.6, -13.5, 22.4, -78.0, 19.4]
goal: [-93.9, -49.9, -60.4, -27.0, 69.7, 86.1, -3.4, -44.0, 38.4, -49.0, -85.0, 14.1]
