# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 28, 12 joints, 4 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p028.yaml
world: ../worlds/p028.yaml
angle_unit: deg
start: [-58.1, -19.1, -9.3, -0.8, 29.6, -39.5, -18.6, 6.7, -51.8, 1.5, 15.9, 49.7]
goal: [3.2, 45.5, -8.2, -10.7, 124.3, -64.4, -39.3, -9.8, 17.5, 53.3, 11.0, -97.2]
