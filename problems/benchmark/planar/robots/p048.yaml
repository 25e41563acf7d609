# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 48, 6 joints, 8 obstacles, draw 6
planar_chain:
  base: [0, 0]
  link_lengths: [8.278, 7.727, 6.533, 6.659, 7.623, 13.18]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
