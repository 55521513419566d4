mrpb_add_test(mrpb_mppi_tests
  SOURCES motion_model_test.cpp critics_test.cpp optimizer_test.cpp plugin_test.cpp
  LIBS mrpb::mppi_core LAYERS mrpb::planner_api)
