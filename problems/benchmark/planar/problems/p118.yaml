# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 118, 5 joints, 7 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p118.yaml
world: ../worlds/p118.yaml
angle_unit: deg
start: [-23.8, 12.8, 22.7, 23.6, -51.4]
goal: [110.8, 0.6, -124.7, -35.8, 31.2]
