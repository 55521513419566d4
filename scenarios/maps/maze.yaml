image: maze.pgm
resolution: 0.1
origin: [-11.999999999999998, -11.999999999999998, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
