# Made by tools/design/generate_planar_case.py --seed 1 (draw 22).
# Table 1 row 1: 2-DOF, links [5, 5], 1 obstacle (Fig. 1a, 1b).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/two_link_5_5.yaml
world: ../../worlds/planar/one_obstacle.yaml
angle_unit: deg
start: [-55.7, -23.4]
goal: [37.5, -39.2]
# No plugins or quality settings: `varplan plan` runs the default pipeline on this case.
# tools/reproduce-paper runs the paper's (pipeline: paper, SBL rho 30, 200 mesh points).
