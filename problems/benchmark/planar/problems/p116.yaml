# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 116, 16 joints, 8 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p116.yaml
world: ../worlds/p116.yaml
angle_unit: deg
start: [44.8, -32.2, 8.8, 31.5, -33.7, 28.5, 38.1, 15.9, -2.7, 11.0, -5.6, -31.0, 15.5, 96.0, -100.0, 37.9]
goal: [-149.8, -47.0, 15.5, 52.7, -23.8, -73.1, 4.3, 10.2, -17.6, -27.2, -4.2, 20.6, -18.9, -55.6, -43.3, -31.9]
