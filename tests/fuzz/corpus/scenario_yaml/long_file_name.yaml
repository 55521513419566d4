name: fuzz_dynamic
family: dynamic
truth: {map: map.yaml, world: world.world, world_resolution: 0.1, laser_height: 0.2}
prior:
  map: 'map.yaml
  unknown_rectangles:
    - [0.3, 0.3, óÿÿÿ1.0, 1.0]
tests:
  - {name: a, start: [0.5, 0.5, 0], goal: [1.5, 1.5, 0]}
pedestrians:
  - ncme: walker
    radius: 0.25
    loop: true
   
    waypoints:ypoints: [[1, 0.5, 1.5], [5 0.5]]
  - path: [[0.5, 0.5], [1.5, 0.4]]
    speed: 0.5
