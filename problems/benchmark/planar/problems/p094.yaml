# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 94, 14 joints, 5 obstacles, draw 4
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p094.yaml
world: ../worlds/p094.yaml
angle_unit: deg
start: [93.4, 9.5, -47.0, 40.1, 61.4, -55.4, -0.1, -47.6, -70.4, 21.2, 62.8, -95.4, -3.2, -15.3]
goal: [56.3, -12.0, 28.7, 19.7, 85.2, 16.3, 40.4, 1.3, -35.4, -49.4, -13.5, -0.3, -50.6, -26.2]
