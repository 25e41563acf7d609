# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 72, 12 joints, 10 obstacles, draw 3
planar_chain:
  base: [0, 0]
  link_lengths: [5.336, 2.372, 4.273, 3.132, 4.617, 3.685, 5.174, 4.977, 4.393, 4.533, 3.815, 3.692]
  link_width: 0.949
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
