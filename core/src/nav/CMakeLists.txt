# The navigation stack of the host: costmaps and the global planner.
mrpb_add_layer(nav PUBLIC mrpb::sim)
include(costmap.cmake)
include(global_planner.cmake)
