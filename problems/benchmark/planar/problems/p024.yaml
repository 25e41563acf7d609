# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 24, 2 joints, 10 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p024.yaml
world: ../worlds/p024.yaml
angle_unit: deg
start: [-114.4, -79.5]
goal: [-63.4, -14.9]
