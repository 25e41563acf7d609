# Made by tools/design/generate_scaling_problems.py: the DOF-scaling case with 2 joints.
format_version: 1
robot: ../../robots/planar/scaling/chain_2.yaml
world: ../../worlds/planar/five_obstacles.yaml
start: [60.0, 15.0]
goal: [-80.0, -15.0]
