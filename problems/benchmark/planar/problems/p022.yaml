# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 22, 4 joints, 11 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p022.yaml
world: ../worlds/p022.yaml
angle_unit: deg
start: [-14.1, -17.4, 10.9, -68.7]
goal: [-177.1, 23.9, 11.4, -63.7]
