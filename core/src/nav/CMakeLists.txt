# The navigation stack of the host: costmaps and the global planner.
include(costmap.cmake)
include(global_planner.cmake)
