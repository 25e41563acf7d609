planar_chain:
  base: [0, 0]
  link_lengths: [5, 5]
  link_width: 1
  joint_limits: [[-90, 90], [-170, 170]]
