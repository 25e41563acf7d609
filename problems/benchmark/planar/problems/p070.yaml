# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 70, 8 joints, 10 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p070.yaml
world: ../worlds/p070.yaml
angle_unit: deg
start: [132.8, 61.1, -11.5, -25.6, 56.3, 14.9, -104.2, -98.4]
goal: [29.3, -75.3, -22.6, 1.5, 1.6, -5.8, 19.6, -48.8]
