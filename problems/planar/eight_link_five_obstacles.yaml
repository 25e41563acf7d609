# Made by tools/design/generate_planar_case.py --seed 5 (draw 33).
# Table 1 row 5: 8-DOF, 5 obstacles (Fig. 4).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/eight_link.yaml
world: ../../worlds/planar/five_obstacles_wide.yaml
angle_unit: deg
start: [-49.9, 21.6, 2.5, 13.4, 11.0, 29.2, 17.1, 37.6]
goal: [81.1, 27.8, 31.5, -14.1, 21.6, 7.0, -39.3, 39.1]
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
