# Planner-side helpers that plugins may link (header-only; never part of the ABI).
add_library(mrpb_plugin_common INTERFACE)
add_library(mrpb::plugin_common ALIAS mrpb_plugin_common)
target_include_directories(mrpb_plugin_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrpb_plugin_common INTERFACE mrpb::planner_api)
