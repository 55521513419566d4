# Scenario files, the MRPB importer and the procedural generators of the built-in suite.
mrpb_add_layer(scenario SOURCES
  gazebo_world.cpp
  mrpb_import.cpp
  scenario_file.cpp
  scenario_resolve.cpp
  yaml_fields.cpp
  PUBLIC mrpb::metrics
  PRIVATE Eigen3::Eigen yaml-cpp pugixml::pugixml)
set_source_files_properties(scenario_resolve.cpp PROPERTIES COMPILE_DEFINITIONS
  "MRPB_SOURCE_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\";MRPB_INSTALL_SCENARIOS_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/mrpb/scenarios\"")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mrpb/scenarios)
add_subdirectory(generators)
