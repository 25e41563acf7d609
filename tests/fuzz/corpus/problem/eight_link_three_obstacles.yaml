# Made by tools/design/generate_planar_case.py --seed 4 (draw 15).
# Table 1 row 4: 8-DOF, links [8, 8, 7, 7, 6, 6, 6, 6], 3 obstacles (Fig. 3).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/eight_link.yaml
world: ../../worlds/planar/three_obstacles.yaml
angle_unit: deg
start: [102.9, -31.7, -24.0, -29.0, -1.7, 3.7, 3.2, -11.0]
goal: [179, 20.7, -37.0, -27.8, -22.5, -20.9, 5.9, -24.4]
# No plugins or quality settings: `varplan plan` runs the default pipeline on this case.
# tools/reproduce-paper runs the paper's (pipeline: paper, SBL rho 30, 200 mesh points).
