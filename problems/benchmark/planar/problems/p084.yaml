# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 84, 20 joints, 8 obstacles, draw 0
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p084.yaml
world: ../worlds/p084.yaml
angle_unit: deg
start: [157.6, 40.8, -17.5, -48.9, -41.1, -69.5, -14.9, 72.4, 58.0, -78.5, 56.1, 35.2, 27.1, -17.3, -79.1, 22.1, 16.1, 77.4, -34.6, -20.8]
goal: [150.0, 10.7, 12.6, 9.3, 55.0, 35.9, -14.2, 1.4, 15.6, 72.5, 3.3, -57.0, -11.5, 8.3, -40.5, 32.6, 25.6, 53.7, 14.5, -12.1]
