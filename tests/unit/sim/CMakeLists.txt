mrpb_add_test(mrpb_sim_tests SOURCES
  pedestrian_test.cpp
  rect_merge_test.cpp
  world_test.cpp
  laser_test.cpp
  surface_distance_test.cpp
  contact_property_test.cpp LAYERS mrpb::map mrpb::sim)
