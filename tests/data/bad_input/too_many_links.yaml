format_version: 1
robot: too_many_links_robot.yaml
world: ../good/one_box.yaml
start: [0, 0]
goal: [0, 0]
