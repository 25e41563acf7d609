# One square obstacle well clear of the arm's sweep in the example move, inside bounds.
polygons:
  - [[-35, -35], [-28, -35], [-28, -28], [-35, -28]]
bounds: [-50, -50, 50, 50]
