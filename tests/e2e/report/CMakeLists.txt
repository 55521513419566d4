mrpb_add_test(mrpb_report_tests SOURCES report_test.cpp report_check.cpp report_stats_check.cpp
  bench_json_test.cpp compute_report_test.cpp report_viewers_test.cpp
  LIBS mrpb::planner_bench nlohmann_json::nlohmann_json)
target_compile_definitions(mrpb_report_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>"
  MRPB_BENCH_SAMPLE="${CMAKE_CURRENT_SOURCE_DIR}/param_scaling_sample.json"
  MRPB_REPORT_PY="${PROJECT_SOURCE_DIR}/scripts/report.py")
add_dependencies(mrpb_report_tests mrpb mrpb_dwa mrpb_teb mrpb_pure_pursuit_c test_nan)
