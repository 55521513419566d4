image: acute_turn.pgm
resolution: 0.05
origin: [-7, -4, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
