# A 2-link arm swings from pointing down to pointing up past a box: with the elbow
# bent one way or the other around it (two homotopy classes; the joint limits stop
# the arm from going round the back).
format_version: 1
robot: two_link.yaml
world: one_box.yaml
start: [-90, 0]
goal: [90, 0]
plugins:
  seed: sbl
seed_planner:
  rng_seed: 1
variational:
  mesh_points: 100
multi_start:
  seeds: 8
  threads: 2
