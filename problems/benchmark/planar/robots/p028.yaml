# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 28, 12 joints, 4 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [4.362, 5.237, 5.402, 4.945, 3.068, 3.549, 3.679, 3.074, 2.514, 4.621, 5.055, 4.494]
  link_width: 1.006
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
