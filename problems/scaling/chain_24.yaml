# Made by tools/design/generate_scaling_problems.py: the DOF-scaling case with 24 joints.
format_version: 1
robot: ../../robots/planar/scaling/chain_24.yaml
world: ../../worlds/planar/five_obstacles.yaml
start: [60.0, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25]
goal: [-80.0, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25, -1.25]
