# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 79, 14 joints, 3 obstacles, draw 5
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p079.yaml
world: ../worlds/p079.yaml
angle_unit: deg
start: [9.0, -18.3, 2.2, 5.8, -32.9, 9.0, 18.3, 45.4, 12.7, 16.9, 71.1, 17.0, -76.3, -6.2]
goal: [-19.8, -34.6, -82.6, -102.2, 25.5, -41.6, -0.4, 14.7, -10.1, 125.0, -93.2, -82.5, 16.8, 51.6]
