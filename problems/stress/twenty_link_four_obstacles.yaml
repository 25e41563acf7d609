# A 20-DOF chain (links 20 x 3, reach 60) in the 10- and 12-DOF cases' workspace, beyond the
# paper's cases: a half turn with a slight curl. Start and goal are clear; the straight
# joint-space segment between them collides.
format_version: 1
robot: ../../robots/planar/twenty_link.yaml
world: ../../worlds/planar/four_obstacles.yaml
angle_unit: deg
start: [-150, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5]
goal: [150, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5, -5]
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
