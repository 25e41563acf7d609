# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 73, 8 joints, 3 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p073.yaml
world: ../worlds/p073.yaml
angle_unit: deg
start: [149.1, -37.1, -15.4, 39.0, -23.9, 37.1, 42.3, 12.1]
goal: [103.5, -29.4, -106.3, 19.1, -13.4, -3.0, -13.8, -35.5]
