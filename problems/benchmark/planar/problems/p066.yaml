# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 66, 12 joints, 9 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p066.yaml
world: ../worlds/p066.yaml
angle_unit: deg
start: [-78.1, -62.9, 21.9, -51.0, 49.8, -54.3, 21.8, 52.2, 63.3, 37.7, -4.0, 43.7]
goal: [-25.4, -52.9, -0.2, -18.1, 0.1, 15.2, -1.9, -36.0, 56.3, -32.8, -26.3, 41.8]
