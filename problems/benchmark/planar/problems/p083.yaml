# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 83, 5 joints, 11 obstacles, draw 11
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p083.yaml
world: ../worlds/p083.yaml
angle_unit: deg
start: [21.3, 36.5, 56.6, 5.8, -36.2]
goal: [-146.4, -26.7, 47.8, 17.2, -53.4]
