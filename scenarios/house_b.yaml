name: house_b
family: static
description: "Family house, 11 x 9 m: rooms with tables on legs, chairs, stools and sofas (mrpb generate house, seed 12)"
truth:
  map: maps/house_b.yaml
tests:
  - name: test1
    start: [0.575, 1.675, -1.571]
    goal: [-1.525, -1.975, -1.571]
  - name: test2
    start: [2.875, -1.925, 3.142]
    goal: [-4.125, -0.875, 3.142]
  - name: test3
    start: [1.375, 0.375, -3.142]
    goal: [-3.175, -1.525, -3.142]
