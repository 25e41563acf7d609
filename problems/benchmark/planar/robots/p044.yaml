# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 44, 5 joints, 4 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [8.082, 10.975, 8.735, 10.905, 11.304]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
