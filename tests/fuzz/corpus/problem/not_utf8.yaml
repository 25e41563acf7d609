format_version: 1
robot: ../good/two_link.yaml
# café in Latin-1
world: ../good/one_box.yaml
start: [-90, 0]
goal: [-10, 20]
