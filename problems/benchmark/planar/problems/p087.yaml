# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 87, 5 joints, 6 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p087.yaml
world: ../worlds/p087.yaml
angle_unit: deg
start: [-123.1, 54.2, -18.1, 42.5, 50.1]
goal: [61.8, 43.2, -35.8, -17.9, -10.0]
