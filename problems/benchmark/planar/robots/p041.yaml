# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 41, 12 joints, 7 obstacles, draw 8
planar_chain:
  base: [0, 0]
  link_lengths: [3.05, 3.792, 3.221, 2.805, 4.945, 5.012, 4.618, 5.03, 5.834, 5.439, 3.228, 3.025]
  link_width: 1.122
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
