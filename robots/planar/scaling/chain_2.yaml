# Made by tools/design/generate_scaling_problems.py: 2 links of 22.5 cm.
planar_chain:
  base: [0, 0]
  link_lengths: [22.5, 22.5]
  link_width: 1.5
