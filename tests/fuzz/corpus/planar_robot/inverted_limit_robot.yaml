planar_chain:
  link_lengths: [5, 5]
  joint_limits: [[-180, 180], [170, -170]]
