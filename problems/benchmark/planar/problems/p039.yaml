# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 39, 20 joints, 6 obstacles, draw 3
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p039.yaml
world: ../worlds/p039.yaml
angle_unit: deg
start: [-42.6, -37.0, 68.6, 31.5, -78.7, -138.8, 29.8, 1.1, 42.1, -0.5, 10.2, -23.4, -41.6, 4.4, 46.7, -48.9, -34.8, -8.0, -31.9, 36.0]
goal: [152.9, 27.3, 17.3, -10.2, -29.1, -85.7, -42.0, 36.8, 99.5, -20.9, -31.3, 2.5, 31.0, 33.9, 7.7, 2.3, 75.5, -7.1, -24.6, 18.7]
