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
    start: [-5.85, 9.65, -0]
    goal: [6.15, 0.45, -0]
  - name: test2
    start: [11.55, 6.25, -3.142]
    goal: [-3.45, -3.75, -3.142]
  - name: test3
    start: [7.35, -5.15, 3.142]
    goal: [-9.15, 2.85, 3.142]
