# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 14, 14 joints, 5 obstacles, draw 8
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p014.yaml
world: ../worlds/p014.yaml
angle_unit: deg
start: [-62.5, -31.7, -70.6, -71.6, -14.8, 38.2, 1.3, -129.3, -5.9, 24.1, -4.5, -4.5, 51.0, -8.4]
goal: [-19.1, -18.5, -89.2, -48.8, 54.5, -1.4, 25.7, -8.0, 2.7, 69.3, -8.6, -15.4, 23.2, 96.9]
