mrpb_add_test(map_io_test SOURCES map_io_test.cpp map_limits_test.cpp LAYERS mrpb::map)
mrpb_add_test(distance_field_test SOURCES distance_field_test.cpp LAYERS mrpb::map)
mrpb_add_test(huge_page_allocator_test SOURCES huge_page_allocator_test.cpp
  LAYERS mrpb::map mrpb::sim)
