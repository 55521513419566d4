# The `mrpb` command line: main.cpp dispatches to one file per subcommand.
add_executable(mrpb)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(mrpb PRIVATE ${cli_sources})
target_link_libraries(mrpb PRIVATE mrpb::core mrpb::planner_bench CLI11::CLI11 nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_definitions(mrpb PRIVATE MRPB_SOURCE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
  MRPB_INSTALL_SCRIPTS_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/mrpb/scripts")
mrpb_warnings(mrpb)
install(TARGETS mrpb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/report.py ${PROJECT_SOURCE_DIR}/scripts/sweep_report.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mrpb/scripts)
# Modules the scripts import from their own folder.
install(FILES ${PROJECT_SOURCE_DIR}/scripts/pgm.py ${PROJECT_SOURCE_DIR}/scripts/report_tables.py
  ${PROJECT_SOURCE_DIR}/scripts/report_plots.py ${PROJECT_SOURCE_DIR}/scripts/compute_report.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mrpb/scripts)
