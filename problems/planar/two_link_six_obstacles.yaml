# Made by tools/design/generate_planar_case.py --seed 2 (draw 20).
# Table 1 row 2: 2-DOF, links [6, 4], 6 obstacles (Fig. 1c, 1d).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/two_link_6_4.yaml
world: ../../worlds/planar/six_obstacles.yaml
angle_unit: deg
start: [-13.6, 37.1]
goal: [112.6, 35.3]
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
