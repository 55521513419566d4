# The replay and recording of `mrpb bench` (mrpb/planner_bench.hpp, mrpb/bench_runner.hpp).
mrpb_add_test(mrpb_bench_tests SOURCES planner_bench_test.cpp bench_runner_test.cpp
  LIBS nlohmann_json::nlohmann_json LAYERS mrpb::planner_bench)
add_dependencies(mrpb_bench_tests mrpb_pure_pursuit_c test_crash)
