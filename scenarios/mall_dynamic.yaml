name: mall_dynamic
family: dynamic
description: "Shopping mall, 30 x 30 m: shops around a T of 4 m galleries with columns (mrpb generate mall, seed 3); 2 people walking the corridors"
truth:
  map: maps/mall.yaml
tests:
  - name: test1
    start: [13.5, 6.25, 3.142]
    goal: [-13.5, 6.25, 3.142]
  - name: test2
    start: [-0.3, -13.5, 1.571]
    goal: [-0.3, 5.25, 1.571]
  - name: test3
    start: [6.75, -11.15, 1.571]
    goal: [6.55, 13.95, 1.571]
pedestrians:
  - name: person1
    radius: 0.25
    loop: true
    waypoints:
      - [0, 3.531, 6.25]
      - [18.4, 9.294, 6.25]
      - [23.7, 9.294, 6.25]
      - [42.099999999999994, 3.531, 6.25]
      - [47.4, 3.531, 6.25]
  - name: person2
    radius: 0.25
    loop: true
    waypoints:
      - [0, -0.3, 0.253]
      - [19.9, -0.3, -7.057]
      - [28.099999999999998, -0.3, -7.057]
      - [48, -0.3, 0.253]
      - [56.199999999999996, -0.3, 0.253]
