# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 9, 4 joints, 4 obstacles, draw 1
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../robots/p009.yaml
world: ../worlds/p009.yaml
angle_unit: deg
start: [179.5, -8.2, 54.7, 24.0]
goal: [-37.2, -26.7, 4.9, -8.6]
