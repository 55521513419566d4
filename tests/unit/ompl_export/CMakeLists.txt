mrpb_add_test(mrpb_ompl_export_tests SOURCES ompl_export_test.cpp LAYERS mrpb::results)
