name: fuzz_world
family: partially_unknown
truth:
  world: world.world
tests:
  - start: [0.0, 0.0, 0]
    goal: [2.0, 0.0, 1]
