# The plugin host: finding, loading and checking plugins, planner instances, parameter sets.
mrpb_add_layer(plugin SOURCES plugin_catalog.cpp plugin_loader.cpp planner_instance.cpp
  planner_host.cpp planner_geometry.cpp param_file.cpp
  PUBLIC mrpb::sandbox
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto ${CMAKE_DL_LIBS})
target_compile_definitions(mrpb_plugin PRIVATE
  MRPB_PLUGIN_BUILD_DIR="${MRPB_PLUGIN_BUILD_DIR}"
  MRPB_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${MRPB_PLUGIN_INSTALL_DIR}")
