# Sources of mrpb_core for this concern: target_sources(mrpb_core PRIVATE ...)
include(costmap.cmake)
