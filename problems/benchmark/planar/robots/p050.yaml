# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 50, 8 joints, 6 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [8.352, 5.96, 8.511, 8.797, 4.293, 4.141, 5.96, 3.986]
  link_width: 1.594
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
