format_version: 1
robot: two_link.yaml
world: one_box.yaml
start: [-90, 0]
goal: [-10, 20]
plugins:
  seed: straight_line
  solver: none
