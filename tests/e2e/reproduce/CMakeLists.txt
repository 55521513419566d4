# `mrpb reproduce` on MRPB data: the suite, the claim table in the database, claims.md, a report.
mrpb_add_test(mrpb_reproduce_e2e_tests SOURCES reproduce_test.cpp)
target_compile_definitions(mrpb_reproduce_e2e_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>")
add_dependencies(mrpb_reproduce_e2e_tests mrpb mrpb_dwa mrpb_teb)
