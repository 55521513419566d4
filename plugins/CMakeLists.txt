# mrpb_add_planner_plugin(name SOURCES ... [LIBS ...]): the same function that the installed
# package offers out-of-tree plugins; here it also puts the module in the build tree's plugins/
# folder (MRPB_PLUGIN_BUILD_DIR, where the host looks first).
include(MrpbPlannerPlugin)

add_subdirectory(common)
foreach(plugin dwa teb ompl mppi rpp examples)
  add_subdirectory(${plugin})
endforeach()
