# What every layer may use: errors, grids, input limits, the version, atomic files and the
# install layout (the last two are private headers that other layers include by path).
mrpb_add_layer(common SOURCES version.cpp atomic_file.cpp input_limits.cpp install_layout.cpp)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS
  "MRPB_VERSION=\"${PROJECT_VERSION}\";MRPB_GIT_REVISION=\"${MRPB_GIT_REVISION}\"")
set_source_files_properties(install_layout.cpp PROPERTIES COMPILE_DEFINITIONS
  "MRPB_INSTALL_PREFIX=\"${CMAKE_INSTALL_PREFIX}\";MRPB_INSTALL_BINDIR=\"${CMAKE_INSTALL_FULL_BINDIR}\"")
