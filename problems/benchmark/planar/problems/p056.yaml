# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 56, 3 joints, 5 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p056.yaml
world: ../worlds/p056.yaml
angle_unit: deg
start: [-177.2, -22.7, 42.1]
goal: [-38.8, 28.8, 6.1]
