mrpb_add_test(mrpb_planner_common_tests
  SOURCES footprint_test.cpp grid_walk_test.cpp distance_transform_test.cpp
  LIBS mrpb::plugin_common)
