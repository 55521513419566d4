mrpb_add_test(metrics_test SOURCES metrics_test.cpp LAYERS mrpb::metrics)
mrpb_add_test(episode_log_test SOURCES episode_log_test.cpp LAYERS mrpb::metrics)
mrpb_add_test(reference_path_test SOURCES reference_path_test.cpp LAYERS mrpb::metrics)
mrpb_add_test(difficulty_test SOURCES difficulty_test.cpp LAYERS mrpb::metrics)
