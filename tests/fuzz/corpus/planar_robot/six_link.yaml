# 6-DOF planar chain, links [10.0, 9.0, 8.0, 7.0, 6.0, 5.0], width 2.
planar_chain:
  base: [0, 0]
  link_lengths: [10.0, 9.0, 8.0, 7.0, 6.0, 5.0]
  link_width: 2
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
