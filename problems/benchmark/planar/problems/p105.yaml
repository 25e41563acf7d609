# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 105, 2 joints, 4 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p105.yaml
world: ../worlds/p105.yaml
angle_unit: deg
start: [-179.7, -16.6]
goal: [-21.3, -51.4]
