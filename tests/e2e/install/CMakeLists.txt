# mrpb as a toolkit: the documented plugin builds out of tree against the build tree's package,
# and an install into a fresh prefix is complete and finds its own plugins and scenarios.
mrpb_add_test(mrpb_install_tests SOURCES install_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(mrpb_install_tests PRIVATE
  MRPB_CLI="$<TARGET_FILE:mrpb>"
  MRPB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRPB_BUILD_DIR="${PROJECT_BINARY_DIR}"
  MRPB_CMAKE="${CMAKE_COMMAND}"
  MRPB_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
  MRPB_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  MRPB_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
  MRPB_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
  MRPB_INSTALL_INCLUDEDIR="${CMAKE_INSTALL_INCLUDEDIR}"
  MRPB_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")
# `cmake --install` copies every installed target, so all of them must be built.
add_dependencies(mrpb_install_tests mrpb ${mrpb_planner_plugins})
