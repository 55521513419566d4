mrpb_add_test(mrpb_sandbox_tests SOURCES sandbox_test.cpp LAYERS mrpb::sandbox)
