# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 18, 10 joints, 4 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [5.564, 4.575, 3.399, 3.88, 5.356, 3.878, 6.218, 6.602, 5.886, 4.641]
  link_width: 1.36
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
