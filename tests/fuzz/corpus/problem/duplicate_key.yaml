format_version: 1
robot: ../good/two_link.yaml
world: ../good/one_box.yaml
angle_unit: deg
start: [-90, 0]
goal: [-10, 20]
angle_unit: rad
plugins:
  seed: straight_line
  solver: none
