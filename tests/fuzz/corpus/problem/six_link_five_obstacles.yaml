# Made by tools/design/generate_planar_case.py --seed 3 (draw 8).
# Table 1 row 3: 6-DOF, links [10, 9, 8, 7, 6, 5], 5 obstacles (Fig. 2).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/six_link.yaml
world: ../../worlds/planar/five_obstacles.yaml
angle_unit: deg
start: [45.7, -37.8, 39.4, -34.2, 35.8, 22.6]
goal: [-81.7, -21.6, -21.2, 17.4, 14.0, 36.7]
# No plugins or quality settings: `varplan plan` runs the default pipeline on this case.
# tools/reproduce-paper runs the paper's (pipeline: paper, SBL rho 30, 200 mesh points).
