# Made by tools/design/generate_planar_case.py --seed 5 (draw 33).
# Table 1 row 5: 8-DOF, 5 obstacles (Fig. 4).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/eight_link.yaml
world: ../../worlds/planar/five_obstacles_wide.yaml
angle_unit: deg
start: [-49.9, 21.6, 2.5, 13.4, 11.0, 29.2, 17.1, 37.6]
goal: [81.1, 27.8, 31.5, -14.1, 21.6, 7.0, -39.3, 39.1]
# No plugins or quality settings: `varplan plan` runs the default pipeline on this case.
# tools/reproduce-paper runs the paper's (pipeline: paper, SBL rho 30, 200 mesh points).
