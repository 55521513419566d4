planner: dwa
params:
  sim_time: 2.5
  vx_samples: 20
  holonomic_robot: false
