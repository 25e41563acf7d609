# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 3, 12 joints, 8 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [4.278, 3.175, 3.965, 4.214, 3.772, 4.703, 2.667, 4.092, 4.094, 5.382, 5.306, 4.352]
  link_width: 1.067
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
