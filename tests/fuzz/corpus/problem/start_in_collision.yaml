format_version: 1
robot: ../good/two_link.yaml
world: ../good/one_box.yaml
start: [45, 0]
goal: [-10, 20]
plugins:
  seed: straight_line
  solver: none
