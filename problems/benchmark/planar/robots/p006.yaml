# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 6, 8 joints, 7 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [3.837, 5.684, 4.548, 6.322, 6.711, 7.219, 7.852, 7.827]
  link_width: 1.535
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
