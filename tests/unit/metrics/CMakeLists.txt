mrpb_add_test(metrics_test SOURCES metrics_test.cpp)
mrpb_add_test(episode_log_test SOURCES episode_log_test.cpp)
