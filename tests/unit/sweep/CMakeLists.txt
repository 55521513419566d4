mrpb_add_test(mrpb_sweep_tests SOURCES sweep_design_test.cpp LAYERS mrpb::runner)
add_dependencies(mrpb_sweep_tests test_two_planners)
