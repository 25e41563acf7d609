# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 61, 14 joints, 6 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p061.yaml
world: ../worlds/p061.yaml
angle_unit: deg
start: [-52.6, 146.6, 20.4, 18.8, 20.1, -48.4, -40.9, -49.6, -10.5, 22.7, 15.7, 2.9, -96.7, 37.8]
goal: [111.5, 30.0, -62.6, -42.7, -9.6, -38.4, -0.0, 42.6, -2.5, -20.5, -1.4, 2.2, -31.0, 69.0]
