# Made by tools/design/generate_scaling_problems.py: 4 links of 11.25 cm.
planar_chain:
  base: [0, 0]
  link_lengths: [11.25, 11.25, 11.25, 11.25]
  link_width: 1.5
