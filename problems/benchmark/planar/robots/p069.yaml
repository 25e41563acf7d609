# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 69, 8 joints, 7 obstacles, draw 10
planar_chain:
  base: [0, 0]
  link_lengths: [6.868, 7.632, 6.276, 5.805, 3.805, 5.874, 7.956, 5.784]
  link_width: 1.522
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
