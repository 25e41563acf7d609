# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 5, 12 joints, 4 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [5.201, 3.882, 3.921, 5.72, 4.688, 3.549, 4.391, 3.138, 2.948, 5.551, 3.776, 3.234]
  link_width: 1.179
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
