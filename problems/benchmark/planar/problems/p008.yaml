# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 8, 14 joints, 6 obstacles, draw 11
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p008.yaml
world: ../worlds/p008.yaml
angle_unit: deg
start: [152.9, -3.3, 15.9, -58.5, -41.0, 27.8, -35.9, 46.4, -11.4, -27.8, 57.3, -4.3, 28.5, -80.8]
goal: [-20.9, 29.1, 12.5, -88.7, -48.6, 49.1, 65.6, -46.0, -30.6, 31.4, -66.5, 76.0, 30.9, -31.1]
