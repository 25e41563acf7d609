# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 77, 20 joints, 4 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p077.yaml
world: ../worlds/p077.yaml
angle_unit: deg
start: [43.2, 20.2, 86.3, -72.3, 71.1, 45.5, 16.3, -31.6, -11.5, 11.2, 63.6, 42.7, -35.2, 25.3, -104.8, 12.5, 55.1, -70.3, -53.7, -7.2]
goal: [169.1, 16.1, 72.2, -7.9, -2.7, 26.6, -8.9, 43.0, -21.9, 33.9, -13.9, 13.5, -104.9, -8.7, 7.7, 63.6, 53.3, -17.6, -10.3, -111.2]
