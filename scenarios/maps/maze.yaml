image: maze.pgm
resolution: 0.05
origin: [-11.674999999999999, -12.399999999999999, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
