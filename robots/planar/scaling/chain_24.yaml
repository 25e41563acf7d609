# Made by tools/design/generate_scaling_problems.py: 24 links of 1.875 cm.
planar_chain:
  base: [0, 0]
  link_lengths: [1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875, 1.875]
  link_width: 1.5
