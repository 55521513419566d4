name: maze
family: static
description: Maze 16 x 17 cells, 1.3 m corridors with loops, 23 x 25 m (mrpb generate maze, seed 5)
truth:
  map: maps/maze.yaml
tests:
  - name: test1
    start: [-10.875, -11.6, 0]
    goal: [10.875, 11.6, 0]
  - name: test2
    start: [5.4, -4.625, 3.142]
    goal: [-8.95, 4.825, 3.142]
  - name: test3
    start: [3.1, 0.175, 1.571]
    goal: [6.45, 6.925, 1.571]
  - name: test4
    start: [3.55, -1.675, 0]
    goal: [11.05, -1.125, 0]
