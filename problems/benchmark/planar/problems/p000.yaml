# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 0, 10 joints, 4 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p000.yaml
world: ../worlds/p000.yaml
angle_unit: deg
start: [75.0, -34.2, 32.7, -71.0, -53.0, -19.0, 28.8, -32.4, 22.8, 5.6]
goal: [-102.7, -47.7, 46.3, 57.1, -20.6, 10.7, -1.7, 23.6, -71.2, -72.7]
