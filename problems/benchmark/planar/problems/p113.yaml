# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 113, 2 joints, 8 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p113.yaml
world: ../worlds/p113.yaml
angle_unit: deg
start: [63.3, 76.1]
goal: [-126.2, -0.7]
