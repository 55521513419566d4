name: house_b
family: static
description: "Family house, 11 x 9 m: rooms with tables on legs, chairs, stools and sofas (mrpb generate house, seed 12)"
truth:
  map: maps/house_b.yaml
tests:
  - name: test1
    start: [-1.325, -1.975, 1.571]
    goal: [-3.875, 1.725, 1.571]
  - name: test2
    start: [0.225, 3.875, -1.571]
    goal: [2.825, -1.475, -1.571]
  - name: test3
    start: [-3.875, -1.625, 1.571]
    goal: [-1.525, 3.525, 1.571]
