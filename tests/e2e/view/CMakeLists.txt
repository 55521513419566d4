# Frames on real episodes: the trajectory is the same with frames on or off, every shipped
# planner hands over geometry, and `mrpb run` / `mrpb view` on the command line.
mrpb_add_test(mrpb_view_e2e_tests SOURCES frames_e2e_test.cpp view_cli_test.cpp)
target_compile_definitions(mrpb_view_e2e_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>")
add_dependencies(mrpb_view_e2e_tests mrpb ${mrpb_planner_plugins} test_two_planners)
