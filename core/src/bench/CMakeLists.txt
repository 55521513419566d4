# mrpb_planner_bench: timing plan() on recorded closed-loop calls with Google Benchmark, for
# `mrpb bench` and mrpb_bench's PlannerCall (one replay path for both). The top layer beside the
# CLI, outside mrpb::core, as only these two need Google Benchmark.
add_library(mrpb_planner_bench STATIC planner_bench.cpp bench_runner.cpp)
add_library(mrpb::planner_bench ALIAS mrpb_planner_bench)
target_include_directories(mrpb_planner_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrpb_planner_bench
  PUBLIC mrpb::results benchmark::benchmark
  PRIVATE nlohmann_json::nlohmann_json)
mrpb_warnings(mrpb_planner_bench)
