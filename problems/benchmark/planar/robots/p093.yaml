# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 93, 8 joints, 4 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [6.554, 5.31, 7.64, 8.009, 5.587, 3.498, 7.346, 6.055]
  link_width: 1.399
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
