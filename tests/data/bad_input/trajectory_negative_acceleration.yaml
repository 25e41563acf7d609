format_version: 1
robot: ../good/two_link.yaml
world: ../good/one_box.yaml
start: [-90, 0]
goal: [-10, 20]
trajectory:
  max_acceleration: -1
