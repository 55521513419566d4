# mrpb_add_planner_plugin(name SOURCES ...): a MODULE library placed in the build tree's
# plugins/ folder (where the host looks first) and installed beside the others.
function(mrpb_add_planner_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE mrpb::planner_api ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES
    PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY "${MRPB_PLUGIN_BUILD_DIR}"
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  mrpb_warnings(${name})
  install(TARGETS ${name} LIBRARY DESTINATION ${MRPB_PLUGIN_INSTALL_DIR})
endfunction()

# The ABI headers alone: all a plugin needs.
add_library(mrpb_planner_api INTERFACE)
add_library(mrpb::planner_api ALIAS mrpb_planner_api)
target_include_directories(mrpb_planner_api INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_subdirectory(common)
foreach(plugin dwa teb ompl examples)
  add_subdirectory(${plugin})
endforeach()
