mrpb_add_test(mrpb_e2e_tests SOURCES closed_loop_test.cpp suite_test.cpp)
target_compile_definitions(mrpb_e2e_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>")
add_dependencies(mrpb_e2e_tests mrpb mrpb_dwa mrpb_pure_pursuit_c test_two_planners test_nan test_no_command test_crash test_hang)
