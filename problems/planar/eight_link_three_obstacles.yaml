# Made by tools/design/generate_planar_case.py --seed 4 (draw 15).
# Table 1 row 4: 8-DOF, links [8, 8, 7, 7, 6, 6, 6, 6], 3 obstacles (Fig. 3).
# Start and goal are clear; the straight joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/eight_link.yaml
world: ../../worlds/planar/three_obstacles.yaml
angle_unit: deg
start: [102.9, -31.7, -24.0, -29.0, -1.7, 3.7, 3.2, -11.0]
goal: [179, 20.7, -37.0, -27.8, -22.5, -20.9, 5.9, -24.4]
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
