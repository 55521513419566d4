name: maze
family: static
description: Maze 17 x 17 cells, 1.2 m corridors, 24 x 24 m (mrpb generate maze, seed 5)
truth:
  map: maps/maze.yaml
tests:
  - name: test1
    start: [-11.2, -11.2, 0]
    goal: [11.2, 11.2, 0]
  - name: test2
    start: [9.65, -7.05, 3.142]
    goal: [-6.85, -4.25, 3.142]
  - name: test3
    start: [5.75, 2.85, -3.142]
    goal: [-9.15, -9.45, -3.142]
  - name: test4
    start: [11.45, 4.05, -3.142]
    goal: [-10.35, -1.15, -3.142]
