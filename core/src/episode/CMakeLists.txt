# Episodes: the closed loop, what a user names turned into a definition, presets, recordings.
target_sources(mrpb_core PRIVATE episode.cpp episode_setup.cpp observation_log.cpp preset.cpp
  sensor_noise.cpp supervisor.cpp)
set_source_files_properties(preset.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/core PROPERTIES COMPILE_DEFINITIONS
  "MRPB_SOURCE_PRESETS_DIR=\"${PROJECT_SOURCE_DIR}/presets\";MRPB_INSTALL_PRESETS_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/mrpb/presets\"")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/presets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mrpb/presets)
