# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 53, 8 joints, 7 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [5.942, 7.636, 5.974, 7.964, 5.913, 6.286, 5.79, 4.496]
  link_width: 1.798
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
