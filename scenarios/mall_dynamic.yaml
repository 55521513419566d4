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
    start: [-10.55, 4.35, -0]
    goal: [4.45, -8.35, -0]
pedestrians:
  - name: person1
    radius: 0.25
    loop: true
    waypoints:
      - [0, -7.043, 6.25]
      - [53.1, 11.905, 6.25]
      - [106.2, -7.043, 6.25]
  - name: person2
    radius: 0.25
    loop: true
    waypoints:
      - [0, -0.3, -0.224]
      - [33.9, -0.3, -11.862]
      - [67.8, -0.3, -0.224]
