# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 106, 12 joints, 10 obstacles, draw 11
planar_chain:
  base: [0, 0]
  link_lengths: [4.679, 3.273, 6.134, 4.929, 5.479, 3.092, 3.488, 3.38, 3.643, 3.122, 4.028, 4.753]
  link_width: 1.237
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
