mrpb_add_test(costmap_test SOURCES
  costmap_static_test.cpp
  costmap_obstacle_test.cpp
  costmap_inflation_test.cpp
  costmap_rolling_test.cpp
  costmap_bounds_test.cpp
  costmap_map_test.cpp LAYERS mrpb::map mrpb::nav)
