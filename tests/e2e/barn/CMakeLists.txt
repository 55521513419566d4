# The hardest generated BARN worlds and pillar fields found by the barn suite, kept as cases.
mrpb_add_test(barn_regression_test SOURCES barn_regression_test.cpp)
add_dependencies(barn_regression_test ${mrpb_planner_plugins})
