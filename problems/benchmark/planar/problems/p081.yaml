# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 81, 12 joints, 7 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p081.yaml
world: ../worlds/p081.yaml
angle_unit: deg
start: [-43.9, 43.4, 28.9, -5.4, 12.9, 69.4, -41.1, -67.9, 55.5, -55.4, -66.6, 71.4]
goal: [-77.1, 23.2, -31.1, 48.2, 15.1, -39.4, 3.7, -44.9, -6.9, -19.0, -10.0, -48.8]
