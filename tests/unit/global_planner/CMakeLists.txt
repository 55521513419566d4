mrpb_add_test(global_planner_test SOURCES global_planner_test.cpp global_planner_random_test.cpp
  prune_plan_test.cpp LAYERS mrpb::map mrpb::nav)
