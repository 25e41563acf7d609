# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 38, 3 joints, 4 obstacles, draw 9
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p038.yaml
world: ../worlds/p038.yaml
angle_unit: deg
start: [-163.1, 76.3, 52.7]
goal: [163.0, -59.2, 35.9]
