# Sources of mrpb_core for this concern: target_sources(mrpb_core PRIVATE ...)
include(global_planner.cmake)
