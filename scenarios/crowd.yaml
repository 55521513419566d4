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
      - [0, 3.5, 6.9]
      - [25.3, -2.9, 0.7]
      - [29.5, -3.6, -0.6]
      - [58.8, 3.5, 6.9]
  - name: person2
    radius: 0.25
    loop: true
    waypoints:
      - [0, 3.5, 1.6]
      - [35.3, -1.8, 6]
      - [55.5, 1.7, 7.8]
      - [88.6, 3.5, 1.6]
  - name: person3
    radius: 0.25
    loop: true
    waypoints:
      - [0, -3.1, 4.4]
      - [14.6, -3, 6.9]
      - [57.9, -2.9, -0.5]
      - [86.6, -3.1, 4.4]
  - name: person4
    radius: 0.25
    loop: true
    waypoints:
      - [0, 0.6, 6.5]
      - [17.8, -3.4, 0.9]
      - [29.3, 0.7, -0.8]
      - [48.2, 0.6, 6.5]
  - name: person5
    radius: 0.25
    loop: true
    waypoints:
      - [0, -3.2, 1.9]
      - [9.1, -0.6, 3.6]
      - [18.2, -3.2, 1.9]
  - name: person6
    radius: 0.25
    loop: true
    waypoints:
      - [0, -2.5, 2.1]
      - [12.2, 0.6, 2.1]
      - [35.4, -3.8, 6]
      - [51.599999999999994, -2.5, 2.1]
