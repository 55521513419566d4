# The TEB planners in closed loop on the MRPB static and partially unknown scenarios.
mrpb_add_test(mrpb_teb_e2e_tests SOURCES teb_closed_loop_test.cpp)
add_dependencies(mrpb_teb_e2e_tests mrpb_teb)
