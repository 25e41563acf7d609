# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 26, 2 joints, 10 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p026.yaml
world: ../worlds/p026.yaml
angle_unit: deg
start: [165.3, -101.6]
goal: [-47.5, -14.6]
