# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 111, 5 joints, 4 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p111.yaml
world: ../worlds/p111.yaml
angle_unit: deg
start: [-82.4, -18.6, 41.7, -40.4, 83.1]
goal: [13.3, -15.2, 36.7, -5.3, -25.0]
