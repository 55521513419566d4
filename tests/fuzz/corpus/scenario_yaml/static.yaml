name: fuzz_static
family: static
description: a walled room
truth:
  map: map.yaml
tests:
  - name: test1
    start: [0.5, 0.5, 0]
    goal: [1.5, 1.5, 3.14159]
    time_limit: 60
  - start: [1.0, 0.5, -1.57]
    goal: [0.5, 1.5, 0.5]
robot:
  radius: 0.2
  max_vx: 0.5
laser:
  beams: 181
  fov: 3.14
  range_min: 0.05
  range_max: 10
time_limit: 100
