# Made by tools/design/generate_planar_case.py --seed 1 (draw 22).
# Table 1 row 1: 2-DOF, links [5, 5], 1 obstacle (Fig. 1a, 1b).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/two_link_5_5.yaml
world: ../../worlds/planar/one_obstacle.yaml
angle_unit: deg
start: [-55.7, -23.4]
goal: [37.5, -39.2]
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
