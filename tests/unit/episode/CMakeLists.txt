mrpb_add_test(mrpb_episode_tests SOURCES preset_test.cpp supervisor_test.cpp sensor_noise_test.cpp
  observation_log_limits_test.cpp LAYERS mrpb::episode)
target_include_directories(mrpb_episode_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src/episode)
add_dependencies(mrpb_episode_tests mrpb_dwa mrpb_teb mrpb_ompl)
