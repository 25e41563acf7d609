# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 72, 12 joints, 10 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p072.yaml
world: ../worlds/p072.yaml
angle_unit: deg
start: [141.5, -18.3, 1.8, 11.5, -15.7, -6.0, -28.2, -16.0, 41.5, -89.7, -19.5, -42.8]
goal: [-103.4, -1.8, -19.2, -53.6, -1.9, 16.7, 16.0, 20.7, 9.5, 3.7, -3.4, -52.8]
