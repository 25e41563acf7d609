# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 104, 6 joints, 6 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p104.yaml
world: ../worlds/p104.yaml
angle_unit: deg
start: [16.4, -38.3, 16.8, 6.4, -36.1, -31.7]
goal: [116.9, -36.7, 53.8, -63.1, 25.5, -65.1]
