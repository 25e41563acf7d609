format_version: 1
robot: ../good/two_link.yaml
world: ../good/one_box.yaml
start: [-90, 175]
goal: [-10, 20]
plugins:
  seed: straight_line
  solver: none
