# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 44, 5 joints, 4 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p044.yaml
world: ../worlds/p044.yaml
angle_unit: deg
start: [161.1, -11.2, -48.2, 9.9, -43.0]
goal: [-81.8, 10.8, 20.9, 32.8, 41.8]
