# The `mrpb` command line's contract: help, errors, exit status and what `mrpb run` writes.
mrpb_add_test(mrpb_cli_tests SOURCES cli_test.cpp hostile_inputs_test.cpp bench_command_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(mrpb_cli_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>")
add_dependencies(mrpb_cli_tests mrpb mrpb_pure_pursuit_c mrpb_dwa test_two_planners)
