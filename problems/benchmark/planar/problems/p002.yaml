# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 2, 14 joints, 6 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p002.yaml
world: ../worlds/p002.yaml
angle_unit: deg
start: [-162.1, -40.0, 0.2, -62.9, 47.4, -5.9, 29.4, -86.2, -18.8, -20.5, -15.4, 50.5, 30.7, -7.6]
goal: [19.2, -45.9, -57.2, 99.4, 10.4, -6.2, -48.1, 69.5, 20.6, 12.3, -40.4, -50.7, 45.0, -47.9]
