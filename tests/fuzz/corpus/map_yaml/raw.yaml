image: img.pgm
resolution: 1
origin: [10, -10, 0]
negate: 1
occupied_thresh: 0.5
free_thresh: 0.2
mode: raw
