# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 73, 8 joints, 3 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [6.62, 5.093, 6.108, 3.75, 6.045, 7.29, 7.886, 7.208]
  link_width: 1.5
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
