mrpb_add_test(mrpb_teb_tests
  SOURCES edges_test.cpp problem_test.cpp band_test.cpp plan_window_test.cpp obstacles_test.cpp
          command_test.cpp feasibility_test.cpp optimizer_test.cpp plugin_abi_test.cpp
          band_ldlt_test.cpp ipopt_band_solver_test.cpp ipopt_clock_test.cpp teb_planner_test.cpp
          oscillation_test.cpp whitened_problem_test.cpp nlopt_solver_test.cpp
  LIBS mrpb_teb_band_optimizer mrpb_teb_testing PkgConfig::IPOPT ${CMAKE_DL_LIBS} LAYERS mrpb::plugin)
add_dependencies(mrpb_teb_tests mrpb_teb)
target_compile_definitions(mrpb_teb_tests PRIVATE MRPB_TEB_PLUGIN_DIR="${MRPB_PLUGIN_BUILD_DIR}")
