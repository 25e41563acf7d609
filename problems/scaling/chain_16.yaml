# Made by tools/design/generate_scaling_problems.py: the DOF-scaling case with 16 joints.
format_version: 1
robot: ../../robots/planar/scaling/chain_16.yaml
world: ../../worlds/planar/five_obstacles.yaml
start: [60.0, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875]
goal: [-80.0, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875, -1.875]
