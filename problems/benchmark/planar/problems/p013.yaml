# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 13, 12 joints, 5 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p013.yaml
world: ../worlds/p013.yaml
angle_unit: deg
start: [-133.9, -67.6, -14.2, -47.1, -31.8, -6.4, 16.1, -12.3, -31.2, -89.8, -100.2, 63.4]
goal: [155.1, -30.3, -63.0, -17.4, -0.7, -13.8, -16.2, -26.0, 47.4, -17.1, -31.9, 68.0]
