name: house_a
family: static
description: "Family house, 11 x 9 m: rooms with tables on legs, chairs, stools and sofas (mrpb generate house, seed 11)"
truth:
  map: maps/house_a.yaml
tests:
  - name: test1
    start: [0.525, 2.825, -3.142]
    goal: [-3.775, 0.675, -3.142]
  - name: test2
    start: [-3.425, 1.025, -0]
    goal: [-0.225, -0.675, -0]
  - name: test3
    start: [-0.825, 1.325, -3.142]
    goal: [-4.025, 1.175, -3.142]
