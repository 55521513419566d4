# mrpb_add_planner_plugin(name SOURCES ... [LIBS ...]): the same function that the installed
# package offers out-of-tree plugins; here it also puts the module in the build tree's plugins/
# folder (MRPB_PLUGIN_BUILD_DIR, where the host looks first).
include(MrpbPlannerPlugin)

# The ABI headers alone: all a plugin needs.
add_library(mrpb_planner_api INTERFACE)
add_library(mrpb::planner_api ALIAS mrpb_planner_api)
target_include_directories(mrpb_planner_api INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_subdirectory(common)
foreach(plugin dwa teb ompl mppi rpp examples)
  add_subdirectory(${plugin})
endforeach()
