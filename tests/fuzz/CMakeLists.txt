# libFuzzer targets, one per input format (configured with -DMRPB_FUZZ=ON and clang; run by
# scripts/fuzz.sh). Each links mrpb_core, built with coverage, ASan and UBSan.
set(mrpb_fuzz_targets pgm map_yaml scenario_yaml gazebo_world params_yaml record_codec results_db)
foreach(target ${mrpb_fuzz_targets})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  # core/src for the private headers of the parsers fuzzed below their public entry points.
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  target_link_libraries(fuzz_${target} PRIVATE mrpb::core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  mrpb_warnings(fuzz_${target})
endforeach()
