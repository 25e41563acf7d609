# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 60, 5 joints, 8 obstacles, draw 10
planar_chain:
  base: [0, 0]
  link_lengths: [9.372, 7.711, 15.866, 8.795, 8.255]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
