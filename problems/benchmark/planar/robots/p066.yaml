# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 66, 12 joints, 9 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [4.093, 3.874, 3.66, 4.044, 4.147, 5.456, 4.198, 5.342, 2.877, 3.698, 4.694, 3.917]
  link_width: 1.151
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
