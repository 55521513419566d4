# One Google Benchmark binary, `mrpb_bench`; each hot path has its own `*_bench.cpp` file, and
# the scenes are the MRPB scenarios the tests use (found as tests/support/mrpb_test_data.hpp says).
# support/ holds the main (registration after flag parsing), the MRPB scenes and the recordings.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(mrpb_bench ${bench_sources}
  support/bench_main.cpp
  support/bench_registration.cpp
  support/mrpb_scenes.cpp
  support/observation_recordings.cpp)
# The planners' own libraries, for the hot paths timed below the ABI (plugins/ is configured first).
target_link_libraries(mrpb_bench PRIVATE mrpb::core mrpb::planner_bench benchmark::benchmark
  mrpb::dwa_core mrpb_teb_band_optimizer mrpb_teb_testing mrpb_ompl_local mrpb::mppi_core mrpb::rpp_core)
target_include_directories(mrpb_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(mrpb_bench PRIVATE
  MRPB_DATA_DEFAULT_DIR="${PROJECT_SOURCE_DIR}/../shared/mrpb"
  MRPB_PLUGIN_BUILD_DIR="${MRPB_PLUGIN_BUILD_DIR}"
  MRPB_BENCH_CACHE_DIR="${CMAKE_BINARY_DIR}/bench_cache")
# The per-call and closed-loop benchmarks load every planner plugin of the build tree.
get_property(planner_plugins GLOBAL PROPERTY MRPB_PLANNER_PLUGINS)
add_dependencies(mrpb_bench ${planner_plugins})
mrpb_warnings(mrpb_bench)
