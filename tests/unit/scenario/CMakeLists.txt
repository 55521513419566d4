mrpb_add_test(scenario_test SOURCES
  scenario_file_test.cpp
  mrpb_import_test.cpp
  generators_test.cpp
  hostile_scenario_test.cpp)
target_compile_definitions(scenario_test PRIVATE
  MRPB_TEST_BUILTIN_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
