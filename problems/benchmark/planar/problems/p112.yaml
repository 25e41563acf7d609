# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 112, 6 joints, 6 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p112.yaml
world: ../worlds/p112.yaml
angle_unit: deg
start: [159.5, 82.4, -24.9, -5.2, 18.9, 47.1]
goal: [106.4, 66.1, -54.8, -7.9, -25.5, -63.9]
