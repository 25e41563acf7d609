# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 107, 20 joints, 6 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p107.yaml
world: ../worlds/p107.yaml
angle_unit: deg
start: [-146.2, 4.3, -32.1, 25.8, -0.2, -23.6, -13.6, 8.2, -32.9, -73.2, -2.0, 13.2, 8.7, 33.1, -8.9, 58.7, -9.0, 37.5, 50.9, 4.4]
goal: [117.4, -24.3, -30.2, 41.6, -38.7, 8.9, -17.3, -3.8, 10.6, -42.6, -69.1, 18.5, 1.6, 33.7, 20.0, -50.2, -0.9, 9.5, -37.9, 70.2]
