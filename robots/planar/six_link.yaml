# 6-DOF planar arm, links [10, 9, 8, 7, 6, 5] (the paper's Fig. 2).
planar_chain:
  base: [0, 0]
  link_lengths: [10, 9, 8, 7, 6, 5]
  link_width: 2
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
