# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 55, 3 joints, 7 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p055.yaml
world: ../worlds/p055.yaml
angle_unit: deg
start: [-179.6, 7.9, 44.1]
goal: [154.9, -3.7, 36.8]
