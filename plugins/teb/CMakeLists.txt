# Plugin: teb — the timed elastic band without g2o, as teb_ipopt and teb_nlopt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET GLOBAL ipopt)
find_package(NLopt REQUIRED)

# The TEB band optimiser: the band, its formulation, both solvers, the feasibility check and the
# command. Two planner modules are built on it: this folder's teb_ipopt / teb_nlopt and the ompl
# plugin's teb_ompl (plugins/ompl), which seeds the same band on an OMPL path; the unit tests and
# the benchmark link it too.
add_library(mrpb_teb_band_optimizer STATIC
  src/auto_resize.cpp
  src/band.cpp
  src/command.cpp
  src/feasibility.cpp
  src/band_ldlt.cpp
  src/ipopt_band_solver.cpp
  src/ipopt_solver.cpp
  src/nlopt_solver.cpp
  src/obstacles.cpp
  src/oscillation.cpp
  src/optimizer.cpp
  src/plan_window.cpp
  src/problem.cpp
  src/reference_solve.cpp
  src/teb_planner.cpp
  src/whitened_problem.cpp)
add_library(mrpb::teb_band_optimizer ALIAS mrpb_teb_band_optimizer)
target_include_directories(mrpb_teb_band_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrpb_teb_band_optimizer
  PUBLIC mrpb::planner_api mrpb::plugin_common Eigen3::Eigen
  PRIVATE PkgConfig::IPOPT NLopt::nlopt)
set_target_properties(mrpb_teb_band_optimizer PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Nothing here reads errno: without it sqrt is one instruction, not a call guarded by a branch
# in the obstacle loop (the values are the same).
target_compile_options(mrpb_teb_band_optimizer PRIVATE -fno-math-errno)
mrpb_warnings(mrpb_teb_band_optimizer)

mrpb_add_planner_plugin(mrpb_teb SOURCES src/plugin.cpp LIBS mrpb_teb_band_optimizer)

# The synthetic corridor scene shared by the TEB tests and benchmark (header-only).
add_library(mrpb_teb_testing INTERFACE)
target_include_directories(mrpb_teb_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/testing)
target_link_libraries(mrpb_teb_testing INTERFACE mrpb::planner_api)
