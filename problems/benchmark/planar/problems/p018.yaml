# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 18, 10 joints, 4 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p018.yaml
world: ../worlds/p018.yaml
angle_unit: deg
start: [122.2, 7.5, 10.3, -13.9, 21.5, 19.9, 43.3, 6.2, 15.6, -26.8]
goal: [-121.8, -3.3, 47.7, 50.3, 15.0, 26.3, -76.2, -33.0, -51.1, 6.0]
