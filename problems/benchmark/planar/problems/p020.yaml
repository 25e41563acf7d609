# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 20, 3 joints, 6 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p020.yaml
world: ../worlds/p020.yaml
angle_unit: deg
start: [92.6, 16.8, 10.4]
goal: [-22.9, 11.3, 25.1]
