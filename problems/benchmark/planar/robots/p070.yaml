# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 70, 8 joints, 10 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [7.289, 6.096, 7.294, 8.411, 4.475, 5.826, 4.819, 5.79]
  link_width: 1.79
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
