mrpb_add_test(mrpb_report_tests SOURCES report_test.cpp report_check.cpp LIBS SQLite::SQLite3)
target_compile_definitions(mrpb_report_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>")
add_dependencies(mrpb_report_tests mrpb mrpb_dwa mrpb_pure_pursuit_c test_nan)
