# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 68, 10 joints, 4 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p068.yaml
world: ../worlds/p068.yaml
angle_unit: deg
start: [-86.1, -61.8, -24.3, -27.0, -62.1, 15.8, -10.8, -26.5, -25.6, -36.7]
goal: [171.3, -62.2, 14.0, -31.0, -0.2, 51.9, 33.5, 2.6, 27.3, 21.5]
