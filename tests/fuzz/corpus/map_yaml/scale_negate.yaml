image: img.pgm
resolution: 0.1
origin: [0, 0, 0]
negate: true
occupied_thresh: 0.9
free_thresh: 0.1
mode: scale
