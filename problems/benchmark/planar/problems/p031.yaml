# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 31, 24 joints, 5 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p031.yaml
world: ../worlds/p031.yaml
angle_unit: deg
start: [-39.2, -9.2, 15.2, -29.6, -12.5, -3.8, -82.3, -12.8, 2.0, -19.1, 6.8, 8.0, 22.2, 40.0, -40.1, 26.7, 12.5, -75.2, 9.4, -20.3, 40.4, 57.3, 90.4, 10.5]
goal: [92.5, 15.1, 6.3, 22.7, 42.0, -20.7, 82.1, 22.1, 62.8, -53.9, 111.7, -116.6, -51.5, 17.7, 7.1, -54.6, -22.7, 28.0, -26.7, -50.6, 35.3, 79.4, -69.8, -48.0]
