# Procedural generators of the built-in suite (`mrpb generate`).
target_sources(mrpb_core PRIVATE
  canvas.cpp
  crowd.cpp
  floor_plan.cpp
  generate.cpp
  maze.cpp
  pacing.cpp
  passage.cpp
  reachability.cpp)
