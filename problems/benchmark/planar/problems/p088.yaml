# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 88, 14 joints, 5 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p088.yaml
world: ../worlds/p088.yaml
angle_unit: deg
start: [-6.9, -14.7, 9.8, 96.7, -9.9, 49.9, 1.2, 70.2, -104.1, 59.1, 77.2, -15.9, 45.9, -37.1]
goal: [176.5, -38.4, -15.5, -51.5, 49.9, 31.1, 50.1, 21.8, -8.9, -66.5, -23.5, -65.2, 36.0, -9.7]
