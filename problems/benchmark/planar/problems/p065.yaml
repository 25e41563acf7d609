# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 65, 24 joints, 6 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p065.yaml
world: ../worlds/p065.yaml
angle_unit: deg
start: [-139.8, 10.0, -64.5, -69.3, 66.8, -59.7, -32.2, 18.0, 6.2, 37.2, -21.9, -5.8, 28.2, -4.7, 35.2, 72.4, 36.3, 7.1, 8.4, -20.8, 2.4, 40.3, 14.4, 21.7]
goal: [-178.0, -51.6, -37.7, -84.9, -20.5, -0.3, -66.7, -30.7, -20.4, 31.0, 39.2, 48.4, -51.1, -3.4, 11.3, 13.0, -30.3, -3.7, -31.7, -17.9, -0.7, 76.7, -46.2, -20.2]
