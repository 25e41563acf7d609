# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 57, 14 joints, 3 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p057.yaml
world: ../worlds/p057.yaml
angle_unit: deg
start: [14.0, 55.2, -74.1, 54.1, 68.9, -6.3, 48.3, -23.2, -50.9, 42.2, -3.3, -54.3, 31.5, -0.5]
goal: [-155.6, -27.7, -25.5, 42.4, -13.0, -37.9, 8.5, -61.6, 40.0, -28.4, -40.1, -38.4, 69.9, 41.6]
