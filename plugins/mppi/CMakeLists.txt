# Plugin: mppi. The planner lives in a static library that the module, the unit tests and the
# benchmark link.
add_library(mrpb_mppi_core STATIC
  src/motion_model.cpp
  src/noise.cpp
  src/savitzky_golay.cpp
  src/local_map.cpp
  src/local_path.cpp
  src/critic_data.cpp
  src/critics/constraint_critic.cpp
  src/critics/cost_critic.cpp
  src/critics/obstacles_critic.cpp
  src/critics/goal_critic.cpp
  src/critics/goal_angle_critic.cpp
  src/critics/path_align_critic.cpp
  src/critics/path_follow_critic.cpp
  src/critics/path_angle_critic.cpp
  src/critics/prefer_forward_critic.cpp
  src/critics/twirling_critic.cpp
  src/critic_manager.cpp
  src/params.cpp
  src/optimizer.cpp
  src/mppi_plugin.cpp)
add_library(mrpb::mppi_core ALIAS mrpb_mppi_core)
target_include_directories(mrpb_mppi_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrpb_mppi_core PUBLIC mrpb::plugin_distance_field Eigen3::Eigen)
# Hidden, so that the module exports nothing but its entry function.
set_target_properties(mrpb_mppi_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Nothing here reads errno: sqrt and friends become single instructions (same values).
target_compile_options(mrpb_mppi_core PRIVATE -fno-math-errno)
mrpb_warnings(mrpb_mppi_core)

mrpb_add_planner_plugin(mrpb_mppi SOURCES src/mppi_module.cpp LIBS mrpb::mppi_core)
