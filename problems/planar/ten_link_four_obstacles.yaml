# Made by tools/design/generate_planar_case.py --seed 6 (draw 1043).
# Table 1 row 6: 10-DOF, 4 obstacles (Fig. 5); the paper gives no link lengths: 10 x 6.
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/ten_link.yaml
world: ../../worlds/planar/four_obstacles.yaml
angle_unit: deg
start: [81.9, -19.4, -22.8, -28.7, -30.3, -13.2, 5.1, -29.0, -24.6, -1.5]
goal: [-17.0, -15.6, -0.9, 16.3, -22.7, -30.7, 34.6, -10.5, -36.5, 2.4]
plugins:
  seed: sbl
  solver: kinsol
seed_planner:
  rng_seed: 1
  time_limit: 30
  sbl:
    max_milestones: 20000
    rho: 30
variational:
  # Fine enough that no mesh segment sweeps the arm past the short reach of the
  # potential (about 0.8 cm for c1 = 1e30, d0 = 0.1) between its midpoints.
  mesh_points: 200
