format_version: 1
robot: ../good/two_link.yaml
world: degenerate_world.yaml
start: [-90, 0]
goal: [-10, 20]
plugins:
  seed: straight_line
  solver: none
