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
    start: [1.45, 10.35, -1.571]
    goal: [-10.35, -3.95, -1.571]
pedestrians:
  - name: person1
    radius: 0.25
    loop: true
    waypoints:
      - [0, -5.243, 0.4]
      - [49.2, 12.157, 0.4]
      - [98.4, -5.243, 0.4]
  - name: person2
    radius: 0.25
    loop: true
    waypoints:
      - [0, 5.7, -8.802]
      - [58.9, 5.7, 9.88]
      - [117.8, 5.7, -8.802]
