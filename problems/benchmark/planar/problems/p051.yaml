# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 51, 2 joints, 11 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p051.yaml
world: ../worlds/p051.yaml
angle_unit: deg
start: [-93.9, -22.8]
goal: [44.7, -19.7]
