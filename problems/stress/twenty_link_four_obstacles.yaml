# A 20-DOF chain (links 20 x 3, reach 60) in the 10- and 12-DOF cases' workspace, beyond the
# paper's cases: a half turn with a slight curl. Start and goal are clear; the straight
# joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/twenty_link.yaml
world: ../../worlds/planar/four_obstacles.yaml
angle_unit: deg
start: [-150, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5]
goal: [150, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5]
# No plugins or quality settings: `varplan plan` runs the default pipeline.
