# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 117, 12 joints, 7 obstacles, draw 5
planar_chain:
  base: [0, 0]
  link_lengths: [3.907, 4.32, 4.672, 5.088, 4.411, 3.378, 4.197, 3.691, 3.158, 5.302, 4.482, 3.395]
  link_width: 1.263
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
