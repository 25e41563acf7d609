# Made by tools/design/generate_scaling_problems.py: the DOF-scaling case with 8 joints.
format_version: 1
robot: ../../robots/planar/scaling/chain_8.yaml
world: ../../worlds/planar/five_obstacles.yaml
start: [60.0, 3.75, 3.75, 3.75, 3.75, 3.75, 3.75, 3.75]
goal: [-80.0, -3.75, -3.75, -3.75, -3.75, -3.75, -3.75, -3.75]
