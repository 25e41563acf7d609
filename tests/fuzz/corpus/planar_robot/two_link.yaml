# 2-DOF planar arm with links of 5 and 5 (the paper's first case, Fig. 1a).
planar_chain:
  base: [0, 0]
  link_lengths: [5, 5]
  link_width: 2
  joint_limits: [[-180, 180], [-170, 170]]
