# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 96, 20 joints, 4 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p096.yaml
world: ../worlds/p096.yaml
angle_unit: deg
start: [133.4, 9.6, -90.9, 58.4, 48.4, 22.2, -53.8, 7.5, 72.8, 44.0, 54.6, -69.5, -26.9, -26.5, 23.7, 84.9, 35.6, 2.4, 1.6, -56.6]
goal: [-60.5, 41.7, -57.1, 6.5, -17.3, -46.7, -65.2, -9.0, 18.7, -7.0, 36.5, 5.2, -30.8, 80.2, -14.7, -4.5, 28.6, -53.9, 9.3, 58.8]
