format_version: 1
robot: ../good
world: ../good/one_box.yaml
start: [-90, 0]
goal: [-10, 20]
