mrpb_add_test(mrpb_rpp_tests SOURCES regulation_test.cpp collision_check_test.cpp plugin_test.cpp
  LIBS mrpb::rpp_core LAYERS mrpb::planner_api)
