# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 89, 8 joints, 5 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p089.yaml
world: ../worlds/p089.yaml
angle_unit: deg
start: [-179.1, 15.4, -83.0, 46.6, 18.9, -73.6, 0.2, 103.7]
goal: [-65.0, 7.7, 50.0, -75.7, 0.9, -1.8, 7.3, -126.7]
