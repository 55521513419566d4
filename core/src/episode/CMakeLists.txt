# Episodes: the closed loop, what a user names turned into a definition, presets, recordings.
mrpb_add_layer(episode SOURCES episode.cpp episode_scene.cpp episode_setup.cpp observation_log.cpp
  preset.cpp sensor_noise.cpp supervisor.cpp
  PUBLIC mrpb::nav mrpb::metrics mrpb::scenario mrpb::plugin
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
set_source_files_properties(preset.cpp PROPERTIES COMPILE_DEFINITIONS
  "MRPB_SOURCE_PRESETS_DIR=\"${PROJECT_SOURCE_DIR}/presets\";MRPB_INSTALL_PRESETS_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/mrpb/presets\"")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/presets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mrpb/presets)
