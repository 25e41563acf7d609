# One link that cannot pass the wall at 90 degrees: the goal is in another free component.
format_version: 1
robot: one_link.yaml
world: wall.yaml
start: [0]
goal: [170]
plugins:
  seed: sbl
  solver: none
seed_planner:
  sbl:
    max_milestones: 500
