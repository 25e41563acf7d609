# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 3, 12 joints, 8 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p003.yaml
world: ../worlds/p003.yaml
angle_unit: deg
start: [-41.7, 83.7, -33.3, -49.8, -25.0, 94.1, -13.4, -29.5, 33.8, -41.7, 23.3, 41.6]
goal: [103.3, -30.1, 19.3, -41.4, -39.8, 28.4, 85.8, -63.0, 33.9, -49.3, -138.8, -23.6]
