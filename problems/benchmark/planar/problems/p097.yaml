# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 97, 14 joints, 7 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p097.yaml
world: ../worlds/p097.yaml
angle_unit: deg
start: [-112.2, 15.4, 8.5, -51.4, 49.0, -112.7, -15.5, -17.0, 43.4, 37.1, -29.5, 48.6, -31.2, 11.4]
goal: [95.3, 3.2, 14.6, 23.2, -17.7, 2.3, -34.8, 43.3, -32.8, 125.0, 48.5, -12.9, -67.3, 5.4]
