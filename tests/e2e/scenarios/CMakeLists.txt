mrpb_add_test(scenario_e2e_test SOURCES scenarios_e2e_test.cpp)
target_compile_definitions(scenario_e2e_test PRIVATE
  MRPB_TEST_BUILTIN_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(scenario_e2e_test mrpb_dwa test_two_planners)
