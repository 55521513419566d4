name: crowd
family: dynamic
description: Open space crossed by 6 walking people (mrpb generate crowd, seed 6)
truth:
  map: maps/crowd.yaml
tests:
  - name: test1
    start: [0, -4, 1.571]
    goal: [0, 9.5, 1.571]
  - name: test2
    start: [-3, -4, 1.571]
    goal: [3, 9.5, 1.571]
  - name: test3
    start: [3, 9.5, -1.571]
    goal: [-3, -4, -1.571]
pedestrians:
  - name: person1
    radius: 0.25
    loop: true
    waypoints:
      - [0, 2.3, 5.4]
      - [26.4, -2, 5.9]
      - [36.2, -2, 5.9]
      - [62.599999999999994, 2.3, 5.4]
      - [72.4, 2.3, 5.4]
  - name: person2
    radius: 0.25
    loop: true
    waypoints:
      - [0, 0.8, 0.1]
      - [26.8, -2.4, 3]
      - [32.1, -2.4, 3]
      - [58.9, 0.8, 0.1]
      - [64.2, 0.8, 0.1]
  - name: person3
    radius: 0.25
    loop: true
    waypoints:
      - [0, 4, 4.2]
      - [18.5, 2, 7.9]
      - [24.6, 2, 7.9]
      - [43.1, 4, 4.2]
      - [49.2, 4, 4.2]
  - name: person4
    radius: 0.25
    loop: true
    waypoints:
      - [0, -1.2, -0.7]
      - [26, -2.1, 4]
      - [32.3, -2.1, 4]
      - [58.3, -1.2, -0.7]
      - [64.6, -1.2, -0.7]
  - name: person5
    radius: 0.25
    loop: true
    waypoints:
      - [0, 1.9, -1]
      - [24.9, 1.3, 4.3]
      - [31.2, 1.3, 4.3]
      - [56.099999999999994, 1.9, -1]
      - [62.4, 1.9, -1]
  - name: person6
    radius: 0.25
    loop: true
    waypoints:
      - [0, -1.6, 4.2]
      - [16.4, -3.5, 7.9]
      - [25, -3.5, 7.9]
      - [41.4, -1.6, 4.2]
      - [50, -1.6, 4.2]
