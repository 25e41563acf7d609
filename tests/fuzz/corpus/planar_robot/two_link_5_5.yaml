# 2-DOF planar chain, links [5.0, 5.0], width 2.
planar_chain:
  base: [0, 0]
  link_lengths: [5.0, 5.0]
  link_width: 2
  joint_limits: [[-180, 180], [-150, 150]]
