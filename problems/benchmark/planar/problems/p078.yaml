# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 78, 3 joints, 7 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p078.yaml
world: ../worlds/p078.yaml
angle_unit: deg
start: [36.2, 1.0, -13.0]
goal: [-31.5, -82.1, 37.4]
