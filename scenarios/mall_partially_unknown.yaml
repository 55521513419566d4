name: mall_partially_unknown
family: partially_unknown
description: "Shopping mall, 30 x 30 m: shops around a T of 4 m galleries with columns (mrpb generate mall, seed 3); 1 unknown rectangle(s) in the prior"
truth:
  map: maps/mall.yaml
prior:
  unknown_rectangles:
    - [-6.5, -3.85, 6.5, 3.85]
tests:
  - name: test1
    start: [-11.85, 2.95, -0]
    goal: [2.65, -4.25, -0]
  - name: test2
    start: [-0.25, -9.35, 1.571]
    goal: [5.65, 0.75, 1.571]
  - name: test3
    start: [-10.55, 4.35, -0]
    goal: [2.45, -3.35, -0]
