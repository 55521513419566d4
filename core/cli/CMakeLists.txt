# The `mrpb` command line: main.cpp dispatches to one file per subcommand.
add_executable(mrpb)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(mrpb PRIVATE ${cli_sources})
target_link_libraries(mrpb PRIVATE mrpb::core CLI11::CLI11 nlohmann_json::nlohmann_json)
mrpb_warnings(mrpb)
install(TARGETS mrpb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
