# Made by tools/design/generate_scaling_problems.py: 12 links of 3.75 cm.
planar_chain:
  base: [0, 0]
  link_lengths: [3.75, 3.75, 3.75, 3.75, 3.75, 3.75, 3.75, 3.75, 3.75, 3.75, 3.75, 3.75]
  link_width: 1.5
