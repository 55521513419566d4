name: house_a
family: static
description: "Family house, 11 x 9 m: rooms with tables on legs, chairs, stools and sofas (mrpb generate house, seed 11)"
truth:
  map: maps/house_a.yaml
tests:
  - name: test1
    start: [0.375, 3.075, -3.142]
    goal: [-3.375, 0.725, -3.142]
  - name: test2
    start: [3.925, 1.925, -3.142]
    goal: [-3.525, 0.725, -3.142]
  - name: test3
    start: [-0.575, 1.075, 3.142]
    goal: [-3.575, 3.325, 3.142]
