# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 49, 20 joints, 5 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p049.yaml
world: ../worlds/p049.yaml
angle_unit: deg
start: [-19.3, 2.4, 37.4, 6.0, -5.8, 56.9, 11.1, -15.7, 47.5, 13.5, -59.5, 2.1, 36.9, 17.6, -1.6, -65.4, 44.3, -4.5, -37.8, 55.0]
goal: [-83.4, 56.7, -19.4, -40.7, 39.3, -41.7, 47.8, -48.9, 46.9, -1.8, -105.5, 32.6, -17.4, -34.6, -65.6, -40.1, 58.0, -78.8, 91.1, -40.2]
