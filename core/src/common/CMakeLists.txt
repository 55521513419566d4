target_sources(mrpb_core PRIVATE version.cpp atomic_file.cpp input_limits.cpp install_layout.cpp)
set_source_files_properties(install_layout.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/core PROPERTIES COMPILE_DEFINITIONS
  "MRPB_INSTALL_PREFIX=\"${CMAKE_INSTALL_PREFIX}\";MRPB_INSTALL_BINDIR=\"${CMAKE_INSTALL_FULL_BINDIR}\"")
