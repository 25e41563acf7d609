# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 90, 12 joints, 7 obstacles, draw 2
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p090.yaml
world: ../worlds/p090.yaml
angle_unit: deg
start: [179.3, 68.5, -7.3, 52.8, -27.7, -16.1, -52.1, -26.2, 43.0, 42.7, 34.1, -11.3]
goal: [43.2, -42.7, 49.1, 23.9, 39.3, 56.3, 72.8, 20.8, -65.4, -26.9, -54.1, -48.9]
