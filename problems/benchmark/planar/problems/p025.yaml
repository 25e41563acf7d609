# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 25, 5 joints, 9 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p025.yaml
world: ../worlds/p025.yaml
angle_unit: deg
start: [-87.1, 130.1, -15.8, 20.4, 28.1]
goal: [114.0, 78.3, 7.3, -12.9, 73.4]
