# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 92, 16 joints, 5 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p092.yaml
world: ../worlds/p092.yaml
angle_unit: deg
start: [106.5, 15.5, 15.7, 15.1, -32.9, 23.2, -35.0, 40.5, -4.8, -41.4, -26.1, -35.6, -0.5, -97.2, -30.7, -12.9]
goal: [-128.8, 73.7, -43.8, -46.8, -54.8, 41.3, -14.3, -17.4, 43.7, -8.6, -69.7, 20.0, 69.4, 51.9, -75.3, -60.0]
