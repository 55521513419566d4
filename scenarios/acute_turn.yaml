name: acute_turn
family: static
description: Narrow track with two acute turns (132 degree heading change), 110 cm wide (mrpb generate acute, seed 4)
truth:
  map: maps/acute_turn.yaml
tests:
  - name: test1
    start: [-5.2, -1.8, 0]
    goal: [5.208, 1.857, 0]
  - name: test2
    start: [5.208, 1.857, -3.142]
    goal: [-5.2, -1.8, -3.142]
  - name: test3
    start: [-1.464, -1.8, 0]
    goal: [0.539, 1.857, 0]
