planar_chain:
  link_lengths: [10]
  joint_limits: [[-180, 180]]
