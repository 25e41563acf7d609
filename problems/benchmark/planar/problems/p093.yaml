# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 93, 8 joints, 4 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p093.yaml
world: ../worlds/p093.yaml
angle_unit: deg
start: [-158.9, 70.9, -48.2, 52.5, 20.6, 7.9, 32.2, -19.6]
goal: [49.2, 41.0, -71.2, -42.4, 9.2, 48.0, -25.3, -6.1]
