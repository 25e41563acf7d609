# Made by tools/design/generate_planar_case.py --seed 2 (draw 20).
# Table 1 row 2: 2-DOF, links [6, 4], 6 obstacles (Fig. 1c, 1d).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/two_link_6_4.yaml
world: ../../worlds/planar/six_obstacles.yaml
angle_unit: deg
start: [-13.6, 37.1]
goal: [112.6, 35.3]
# No plugins or quality settings: `varplan plan` runs the default pipeline on this case.
# tools/reproduce-paper runs the paper's (pipeline: paper, SBL rho 30, 200 mesh points).
