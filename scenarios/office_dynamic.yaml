name: office_dynamic
family: dynamic
description: "Office floor, 30 x 22 m: offices along a 2 m main corridor and two 1.8 m crossing corridors (mrpb generate office, seed 7); 2 people walking the corridors"
truth:
  map: maps/office.yaml
tests:
  - name: test1
    start: [14, 0.4, 3.142]
    goal: [-14, 0.4, 3.142]
  - name: test2
    start: [5.7, 10, -1.571]
    goal: [5.7, -10, -1.571]
  - name: test3
    start: [-0.95, -10.35, 0]
    goal: [12.25, -3.45, 0]
pedestrians:
  - name: person1
    radius: 0.25
    loop: true
    waypoints:
      - [0, 4.868, 0.4]
      - [16.8, 10.029, 0.4]
      - [26, 10.029, 0.4]
      - [42.8, 4.868, 0.4]
      - [52, 4.868, 0.4]
  - name: person2
    radius: 0.25
    loop: true
    waypoints:
      - [0, 5.7, -7.897]
      - [25.9, 5.7, -0.171]
      - [31.599999999999998, 5.7, -0.171]
      - [57.5, 5.7, -7.897]
      - [63.199999999999996, 5.7, -7.897]
