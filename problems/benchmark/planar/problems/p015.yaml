# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 15, 3 joints, 10 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p015.yaml
world: ../worlds/p015.yaml
angle_unit: deg
start: [-82.7, -1.0, 57.8]
goal: [110.5, 33.5, -85.2]
