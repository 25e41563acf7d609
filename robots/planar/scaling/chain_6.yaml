# Made by tools/design/generate_scaling_problems.py: 6 links of 7.5 cm.
planar_chain:
  base: [0, 0]
  link_lengths: [7.5, 7.5, 7.5, 7.5, 7.5, 7.5]
  link_width: 1.5
