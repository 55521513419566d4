mrpb_add_test(mrpb_sweep_e2e_tests SOURCES sweep_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(mrpb_sweep_e2e_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>")
add_dependencies(mrpb_sweep_e2e_tests mrpb mrpb_dwa)
