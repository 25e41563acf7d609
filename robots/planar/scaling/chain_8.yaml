# Made by tools/design/generate_scaling_problems.py: 8 links of 5.625 cm.
planar_chain:
  base: [0, 0]
  link_lengths: [5.625, 5.625, 5.625, 5.625, 5.625, 5.625, 5.625, 5.625]
  link_width: 1.5
