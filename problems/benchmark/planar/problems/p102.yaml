# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 102, 24 joints, 9 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p102.yaml
world: ../worlds/p102.yaml
angle_unit: deg
start: [-26.2, 73.5, -62.6, 13.5, -39.5, -51.3, 6.1, 22.0, 7.6, 57.4, -10.7, 21.3, -26.8, -50.4, 82.9, 12.0, 30.7, 20.7, 4.7, -10.9, 31.9, -6.2, -52.0, 8.1]
goal: [7.3, 45.2, -12.4, 7.7, 29.1, -69.0, -28.3, 23.9, 15.8, -6.2, 3.3, 75.7, -43.7, 41.5, -48.6, -39.8, -29.7, 45.7, -18.5, -27.5, -30.4, 45.3, -1.0, -33.0]
