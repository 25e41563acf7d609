# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 80, 12 joints, 7 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p080.yaml
world: ../worlds/p080.yaml
angle_unit: deg
start: [-15.4, 31.6, 3.0, -14.6, 76.2, 22.4, 26.1, -28.5, 26.2, -11.2, 29.3, -9.0]
goal: [-142.6, 24.5, -2.5, -11.5, 6.8, 61.4, -33.8, 0.5, 67.4, 26.3, -76.1, -59.7]
