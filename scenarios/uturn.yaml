name: uturn
family: static
description: Narrow passage, 3 continuous U-turns, 100 cm wide (mrpb generate uturn, seed 2)
truth:
  map: maps/uturn.yaml
tests:
  - name: test1
    start: [-2.6, -3.1, 1.571]
    goal: [2.637, -3.1, -1.571]
  - name: test2
    start: [2.637, -3.1, 1.571]
    goal: [-0.854, 2.055, 1.571]
  - name: test3
    start: [-0.854, 2.055, -1.571]
    goal: [2.637, 2.928, -1.571]
