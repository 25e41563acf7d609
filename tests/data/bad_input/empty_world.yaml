# No obstacles, bounds far beyond the 100-link chain.
bounds: [-200, -200, 200, 200]
polygons: []
