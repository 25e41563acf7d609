# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 62, 3 joints, 10 obstacles, draw 5
planar_chain:
  base: [0, 0]
  link_lengths: [15.904, 20.616, 13.48]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
