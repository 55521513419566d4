# One Google Benchmark binary, `mrpb_bench`; each hot path has its own `*_bench.cpp` file, and
# the scenes are the MRPB scenarios the tests use (found as tests/support/mrpb_test_data.hpp says).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(mrpb_bench ${bench_sources})
target_link_libraries(mrpb_bench PRIVATE mrpb::core benchmark::benchmark_main)
target_include_directories(mrpb_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(mrpb_bench PRIVATE
  MRPB_DATA_DEFAULT_DIR="${PROJECT_SOURCE_DIR}/../shared/mrpb"
  MRPB_PLUGIN_BUILD_DIR="${MRPB_PLUGIN_BUILD_DIR}")
mrpb_warnings(mrpb_bench)
