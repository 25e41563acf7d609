# Made by tools/design/generate_scaling_problems.py: the DOF-scaling case with 6 joints.
format_version: 1
robot: ../../robots/planar/scaling/chain_6.yaml
world: ../../worlds/planar/five_obstacles.yaml
start: [60.0, 5.0, 5.0, 5.0, 5.0, 5.0]
goal: [-80.0, -5.0, -5.0, -5.0, -5.0, -5.0]
