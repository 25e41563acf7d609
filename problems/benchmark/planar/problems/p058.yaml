# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 58, 6 joints, 4 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p058.yaml
world: ../worlds/p058.yaml
angle_unit: deg
start: [-162.6, -90.9, -16.4, -83.5, 91.6, 2.0]
goal: [123.7, 34.8, -35.1, -2.9, 12.9, 36.9]
