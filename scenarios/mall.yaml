name: mall
family: static
description: "Shopping mall, 30 x 30 m: shops around a T of 4 m galleries with columns (mrpb generate mall, seed 3)"
truth:
  map: maps/mall.yaml
tests:
  - name: test1
    start: [-11.85, 2.95, -0]
    goal: [11.55, -4.05, -0]
  - name: test2
    start: [-11.65, 13.65, 0]
    goal: [10.05, 14.15, 0]
  - name: test3
    start: [-0.25, -9.35, 0]
    goal: [5.85, -5.15, 0]
  - name: test4
    start: [-10.55, 4.35, -0]
    goal: [4.45, -8.35, -0]
