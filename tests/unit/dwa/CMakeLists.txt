mrpb_add_test(mrpb_dwa_tests
  SOURCES velocity_window_test.cpp trajectory_test.cpp footprint_test.cpp map_grid_test.cpp
          critics_test.cpp scored_sampling_test.cpp stop_rotate_test.cpp plugin_test.cpp
  LIBS mrpb::dwa_core LAYERS mrpb::plugin)
add_dependencies(mrpb_dwa_tests mrpb_dwa)
target_compile_definitions(mrpb_dwa_tests PRIVATE MRPB_DWA_MODULE="$<TARGET_FILE:mrpb_dwa>")
