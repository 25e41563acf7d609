format_version: 1
robot: two_link_wide_limits.yaml
world: tip_box.yaml
start: [0, 50]
goal: [0, -50]
plugins: {seed: straight_line}
variational: {potential: smooth, mesh_points: 100}
