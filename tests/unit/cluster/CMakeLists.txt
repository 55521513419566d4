mrpb_add_test(mrpb_cluster_tests SOURCES cluster_run_test.cpp LAYERS mrpb::cluster mrpb::runner)
add_dependencies(mrpb_cluster_tests test_two_planners)
