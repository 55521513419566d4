# Plugin: ompl — OMPL-guided local planners (ompl_geometric, ompl_control, teb_ompl).
find_package(ompl REQUIRED)

# The testable planner code; the MODULE, the unit tests and the benchmark link it.
# Only ompl_runtime, geometric_solver and control_solver include OMPL headers. teb_ompl is TEB
# whose band starts on an OMPL path, so this links the TEB band optimiser (plugins/teb) for the
# band, its optimisation and the command, rather than keep a second copy of them.
add_library(mrpb_ompl_local STATIC
  src/clearance_checker.cpp
  src/reachability.cpp
  src/unicycle.cpp
  src/local_path.cpp
  src/tracking_controller.cpp
  src/scene.cpp
  src/ompl_runtime.cpp
  src/geometric_solver.cpp
  src/control_solver.cpp
  src/geometric_planner.cpp
  src/control_planner.cpp
  src/teb_ompl_planner.cpp)
target_include_directories(mrpb_ompl_local PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(mrpb_ompl_local SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(mrpb_ompl_local
  PUBLIC mrpb::planner_api mrpb::teb_band_optimizer mrpb::plugin_distance_field
  PRIVATE ${OMPL_LIBRARIES})
set_target_properties(mrpb_ompl_local PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
mrpb_warnings(mrpb_ompl_local)

mrpb_add_planner_plugin(mrpb_ompl SOURCES src/plugin.cpp LIBS mrpb_ompl_local)
