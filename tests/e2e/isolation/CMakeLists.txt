# Isolation from hostile plugins (issue #16): each attack fails its own episodes only.
mrpb_add_test(mrpb_isolation_tests SOURCES isolation_test.cpp catalog_test.cpp run_isolation_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(mrpb_isolation_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>")
add_dependencies(mrpb_isolation_tests mrpb mrpb_dwa test_crash test_hang ${MRPB_HOSTILE_PLUGINS})
