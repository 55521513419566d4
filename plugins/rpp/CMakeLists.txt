# Plugin: rpp. The planner lives in a static library that the module, the unit tests and the
# benchmark link.
add_library(mrpb_rpp_core STATIC
  src/regulation.cpp
  src/collision_check.cpp
  src/rpp_plugin.cpp)
add_library(mrpb::rpp_core ALIAS mrpb_rpp_core)
target_include_directories(mrpb_rpp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrpb_rpp_core PUBLIC mrpb::plugin_common)
# Hidden, so that the module exports nothing but its entry function.
set_target_properties(mrpb_rpp_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
mrpb_warnings(mrpb_rpp_core)
# GCC 12 warns that ParamSchema (planner.hpp) reads the defaults uninitialised in its branch for
# int members, inlined for a Params that has none: a branch never taken.
set_source_files_properties(src/rpp_plugin.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

mrpb_add_planner_plugin(mrpb_rpp SOURCES src/rpp_module.cpp LIBS mrpb::rpp_core)
