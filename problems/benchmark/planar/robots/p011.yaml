# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 11, 8 joints, 10 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [5.153, 5.978, 7.24, 5.898, 7.355, 8.738, 5.176, 4.461]
  link_width: 1.784
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
