# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 117, 12 joints, 7 obstacles, draw 5
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p117.yaml
world: ../worlds/p117.yaml
angle_unit: deg
start: [134.5, -35.6, 27.4, -28.5, -81.9, 34.1, 11.1, -61.4, 29.6, -12.7, -36.1, -3.5]
goal: [-121.0, -47.5, 16.1, -15.4, 33.3, -26.5, -34.3, 67.2, 41.9, 11.9, 47.3, 46.4]
