# A 6-DOF arm swings from pointing right to pointing up; the straight joint-space
# segment is free: the default pipeline's seed planner finds it at once.
format_version: 1
robot: ../../robots/planar/six_link.yaml
world: ../../worlds/planar/open_field.yaml
angle_unit: deg
start: [-20, 10, 10, 10, 10, 10]
goal: [120, -20, -20, -20, -10, 0]
