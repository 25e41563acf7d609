# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 37, 3 joints, 3 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [18.076, 18.877, 13.047]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
