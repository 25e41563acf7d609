# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 119, 2 joints, 3 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p119.yaml
world: ../worlds/p119.yaml
angle_unit: deg
start: [-179.6, -34.2]
goal: [-151.1, 24.8]
