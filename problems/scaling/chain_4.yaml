# Made by tools/design/generate_scaling_problems.py: the DOF-scaling case with 4 joints.
format_version: 1
robot: ../../robots/planar/scaling/chain_4.yaml
world: ../../worlds/planar/five_obstacles.yaml
start: [60.0, 7.5, 7.5, 7.5]
goal: [-80.0, -7.5, -7.5, -7.5]
