# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 37, 3 joints, 3 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p037.yaml
world: ../worlds/p037.yaml
angle_unit: deg
start: [130.5, -24.7, -21.2]
goal: [35.8, -43.8, -22.0]
