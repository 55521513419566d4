# Procedural generators of the built-in suite (`mrpb generate`).
target_sources(mrpb_scenario PRIVATE
  barn.cpp
  canvas.cpp
  cellular_automaton.cpp
  crowd.cpp
  floor_plan.cpp
  generate.cpp
  maze.cpp
  obstacle_field.cpp
  pacing.cpp
  passage.cpp
  pillars.cpp
  reachability.cpp)
