max_vel_x: 0.55
sim_time: 1.7
use_dwa: true
path_distance_bias: 32.0
