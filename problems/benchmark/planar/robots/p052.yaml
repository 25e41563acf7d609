# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 52, 4 joints, 6 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [15.977, 10.049, 10.088, 13.886]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150]]
