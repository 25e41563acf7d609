# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 29, 16 joints, 6 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p029.yaml
world: ../worlds/p029.yaml
angle_unit: deg
start: [-46.6, -30.5, -15.7, -69.2, -78.8, 21.3, -9.5, 16.5, 64.3, 12.8, 43.7, 52.1, 46.5, 35.2, -19.9, -48.5]
goal: [153.4, 107.6, 26.3, 41.5, -35.3, 25.2, 6.6, 2.8, 41.4, -61.5, 10.7, 54.4, 26.4, 9.9, -15.8, 20.4]
