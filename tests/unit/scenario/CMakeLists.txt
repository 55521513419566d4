mrpb_add_test(scenario_test SOURCES
  scenario_file_test.cpp
  mrpb_import_test.cpp
  generators_test.cpp
  barn_generator_test.cpp
  hostile_scenario_test.cpp LAYERS mrpb::scenario)
target_compile_definitions(scenario_test PRIVATE
  MRPB_TEST_BUILTIN_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
# The barn generator's internals (automaton, carving, the passability check) are tested directly.
target_include_directories(scenario_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src/scenario/generators)
