# Plugin: dwa. The planner lives in a static library that the module and the unit tests link.
add_library(mrpb_dwa_core STATIC
  src/velocity_window.cpp
  src/trajectory.cpp
  src/footprint.cpp
  src/occupancy_index.cpp
  src/map_grid.cpp
  src/local_plan.cpp
  src/critics/oscillation_critic.cpp
  src/critics/obstacle_critic.cpp
  src/critics/map_grid_critic.cpp
  src/scored_sampling.cpp
  src/stop_rotate_controller.cpp
  src/dwa_planner.cpp
  src/dwa_plugin.cpp)
add_library(mrpb::dwa_core ALIAS mrpb_dwa_core)
target_include_directories(mrpb_dwa_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrpb_dwa_core PUBLIC mrpb::plugin_common)
# Hidden, so that the module exports nothing but its entry function.
set_target_properties(mrpb_dwa_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
mrpb_warnings(mrpb_dwa_core)

mrpb_add_planner_plugin(mrpb_dwa SOURCES src/dwa_module.cpp LIBS mrpb::dwa_core mrpb::plugin_common)
