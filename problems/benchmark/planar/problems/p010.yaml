# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 10, 20 joints, 11 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p010.yaml
world: ../worlds/p010.yaml
angle_unit: deg
start: [47.6, 27.8, -99.6, -18.9, -35.6, 4.0, -52.2, 138.7, -101.7, 1.0, 18.7, 15.3, -71.4, -40.1, 12.4, -24.8, 90.1, 52.0, -33.0, 5.5]
goal: [112.5, -56.1, 8.2, 21.2, 106.3, 38.9, -14.0, -3.9, 91.6, 21.3, -1.9, -48.2, 92.4, 42.3, -2.1, -20.8, -15.8, -38.4, 16.9, -0.7]
