# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 45, 20 joints, 6 obstacles, draw 6
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p045.yaml
world: ../worlds/p045.yaml
angle_unit: deg
start: [147.8, -29.2, 64.7, -12.5, 37.2, 32.8, 81.9, -35.4, 31.1, 24.0, -43.1, -27.6, -82.5, 3.7, -66.1, -62.6, 25.8, 110.8, 15.1, 4.7]
goal: [78.7, -50.3, -0.2, 14.1, -3.1, -49.3, -47.5, 75.2, -2.6, 25.3, 35.0, -60.8, -77.6, 4.0, -16.1, 56.4, 53.5, 36.1, 6.0, 20.7]
