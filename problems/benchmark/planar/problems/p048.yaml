# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 48, 6 joints, 8 obstacles, draw 6
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p048.yaml
world: ../worlds/p048.yaml
angle_unit: deg
start: [124.8, -29.6, -96.6, -29.2, -47.2, 2.7]
goal: [-28.4, 42.7, -8.0, 30.3, -68.6, -43.4]
