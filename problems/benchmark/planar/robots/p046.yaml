# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 46, 12 joints, 8 obstacles, draw 4
planar_chain:
  base: [0, 0]
  link_lengths: [4.456, 4.109, 3.674, 5.341, 2.952, 5.214, 2.625, 5.159, 5.027, 4.998, 3.321, 3.123]
  link_width: 1.05
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
