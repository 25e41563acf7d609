# Made by tools/design/generate_scaling_problems.py: the DOF-scaling case with 12 joints.
format_version: 1
robot: ../../robots/planar/scaling/chain_12.yaml
world: ../../worlds/planar/five_obstacles.yaml
start: [60.0, 2.5, 2.5, 2.5, 2.5, 2.5, 2.5, 2.5, 2.5, 2.5, 2.5, 2.5]
goal: [-80.0, -2.5, -2.5, -2.5, -2.5, -2.5, -2.5, -2.5, -2.5, -2.5, -2.5, -2.5]
