# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 7, 2 joints, 6 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p007.yaml
world: ../worlds/p007.yaml
angle_unit: deg
start: [122.2, 55.8]
goal: [-82.1, 6.9]
