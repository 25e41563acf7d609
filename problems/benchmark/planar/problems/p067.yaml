# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 67, 2 joints, 7 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p067.yaml
world: ../worlds/p067.yaml
angle_unit: deg
start: [-75.4, 99.4]
goal: [138.2, -1.0]
