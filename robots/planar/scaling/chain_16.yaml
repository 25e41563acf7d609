# Made by tools/design/generate_scaling_problems.py: 16 links of 2.8125 cm.
planar_chain:
  base: [0, 0]
  link_lengths: [2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125]
  link_width: 1.5
