mrpb_add_test(mrpb_ompl_tests
  SOURCES distance_field_test.cpp unicycle_test.cpp tracking_controller_test.cpp
          planners_test.cpp teb_ompl_test.cpp
          solver_endpoints_test.cpp local_path_test.cpp reachability_test.cpp
  LIBS mrpb_ompl_local LAYERS mrpb::planner_api)
