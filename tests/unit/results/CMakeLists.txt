mrpb_add_test(mrpb_results_tests SOURCES results_db_test.cpp param_file_test.cpp sqlite_db_test.cpp
  hostile_results_test.cpp LIBS nlohmann_json::nlohmann_json LAYERS mrpb::analysis)
# The fuzzer's seed records, which must decode (HostileRecord.TheFuzzersSeedsDecode).
target_compile_definitions(mrpb_results_tests PRIVATE
  MRPB_RECORD_SEEDS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/record_codec")
