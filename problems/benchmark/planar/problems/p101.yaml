# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 101, 8 joints, 7 obstacles, draw 5
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p101.yaml
world: ../worlds/p101.yaml
angle_unit: deg
start: [-139.4, -43.9, 12.0, -21.0, 15.2, -41.1, -126.2, 1.6]
goal: [31.3, 26.8, 3.7, -8.2, -31.0, 34.4, -62.6, -31.9]
