# Made by tools/design/generate_planar_case.py --seed 6 (draw 1043).
# Table 1 row 6: 10-DOF, 4 obstacles (Fig. 5); the paper gives no link lengths: 10 x 6.
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/ten_link.yaml
world: ../../worlds/planar/four_obstacles.yaml
angle_unit: deg
start: [81.9, -19.4, -22.8, -28.7, -30.3, -13.2, 5.1, -29.0, -24.6, -1.5]
goal: [-17.0, -15.6, -0.9, 16.3, -22.7, -30.7, 34.6, -10.5, -36.5, 2.4]
# No plugins or quality settings: `varplan plan` runs the default pipeline on this case.
# tools/reproduce-paper runs the paper's (pipeline: paper, SBL rho 30, 200 mesh points).
