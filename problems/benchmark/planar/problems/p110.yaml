# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 110, 12 joints, 9 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p110.yaml
world: ../worlds/p110.yaml
angle_unit: deg
start: [-94.5, -11.2, 9.1, -9.2, -7.9, 53.3, 31.8, 47.8, -0.8, 63.3, 44.3, -18.1]
goal: [-37.1, 15.4, -17.0, -22.0, 43.6, -12.1, 69.6, -21.3, -90.1, 71.0, -51.6, -91.4]
