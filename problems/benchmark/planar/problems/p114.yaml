# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 114, 14 joints, 4 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p114.yaml
world: ../worlds/p114.yaml
angle_unit: deg
start: [161.8, -5.8, -55.9, 33.5, -0.6, -77.8, 30.8, 13.1, -11.1, 4.5, -19.4, 22.5, -2.5, 7.2]
goal: [135.8, 11.3, 53.0, 54.6, -16.7, 30.1, 61.4, -0.9, 17.8, -38.0, 100.4, -23.7, 81.6, 52.0]
