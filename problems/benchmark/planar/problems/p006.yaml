# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 6, 8 joints, 7 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p006.yaml
world: ../worlds/p006.yaml
angle_unit: deg
start: [-151.5, -24.5, 23.7, -18.1, 42.4, 21.0, 39.4, 1.9]
goal: [22.8, -31.9, 48.2, 20.4, -25.1, -34.2, 35.9, 2.5]
