# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 5, 12 joints, 4 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p005.yaml
world: ../worlds/p005.yaml
angle_unit: deg
start: [165.1, 47.1, 9.8, 0.8, 104.9, -20.1, 25.0, 20.5, -22.6, -55.0, -39.6, 41.3]
goal: [46.4, -17.1, -9.4, 10.3, 55.2, -76.8, 19.1, -11.1, 1.9, -11.1, 70.5, 18.0]
