# Made by tools/design/generate_planar_case.py --seed 7 (draw 133).
# Table 1 row 7: 12-DOF in the 10-DOF case's workspace, other start and goal (Fig. 6); links 12 x 5.
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/twelve_link.yaml
world: ../../worlds/planar/four_obstacles.yaml
angle_unit: deg
start: [101.0, -15.7, -19.1, -31.5, -20.9, -27.8, -18.4, 3.3, -14.1, -20.3, 5.5, -36.6]
goal: [179, -24.2, -7.7, -23.7, -29.8, -20.8, 29.7, 0.1, 31.2, -38.8, 35.5, -0.9]
# No plugins or quality settings: `varplan plan` runs the default pipeline on this case.
# tools/reproduce-paper runs the paper's (pipeline: paper, SBL rho 30, 200 mesh points).
