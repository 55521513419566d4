# Planner-side helpers that plugins may link (header-only; never part of the ABI).
add_library(mrpb_plugin_common INTERFACE)
add_library(mrpb::plugin_common ALIAS mrpb_plugin_common)
target_include_directories(mrpb_plugin_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrpb_plugin_common INTERFACE mrpb::planner_api)

# The local costmap's distance field, compiled once; hidden, as the modules that link it export
# nothing but their entry function.
add_library(mrpb_plugin_distance_field STATIC src/distance_field.cpp)
add_library(mrpb::plugin_distance_field ALIAS mrpb_plugin_distance_field)
target_link_libraries(mrpb_plugin_distance_field PUBLIC mrpb::plugin_common)
set_target_properties(mrpb_plugin_distance_field PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
mrpb_warnings(mrpb_plugin_distance_field)
