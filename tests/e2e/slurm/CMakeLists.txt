mrpb_add_test(mrpb_slurm_e2e_tests SOURCES slurm_test.cpp)
target_compile_definitions(mrpb_slurm_e2e_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>")
add_dependencies(mrpb_slurm_e2e_tests mrpb mrpb_dwa)
