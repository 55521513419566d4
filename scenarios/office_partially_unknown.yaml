name: office_partially_unknown
family: partially_unknown
description: "Office floor, 30 x 22 m: offices along a 2 m main corridor and two 1.8 m crossing corridors (mrpb generate office, seed 7); 1 unknown rectangle(s) in the prior"
truth:
  map: maps/office.yaml
prior:
  unknown_rectangles:
    - [-6.5, -3.85, 6.5, 3.85]
tests:
  - name: test1
    start: [-2.55, -8.45, 1.571]
    goal: [-0.35, 2.55, 1.571]
  - name: test2
    start: [10.35, -7.05, 1.571]
    goal: [-0.65, 5.75, 1.571]
  - name: test3
    start: [-5.35, -3.35, -0]
    goal: [6.35, -5.65, -0]
