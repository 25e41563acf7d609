# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 91, 8 joints, 4 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p091.yaml
world: ../worlds/p091.yaml
angle_unit: deg
start: [-13.0, -46.3, -4.3, 47.9, 41.6, 43.7, -21.7, 70.9]
goal: [5.7, -0.0, -21.4, 87.3, -10.3, -14.3, 98.0, 62.2]
