mrpb_add_test(mrpb_view_tests SOURCES planner_geometry_test.cpp frame_codec_test.cpp
  viewer_page_test.cpp LAYERS mrpb::view)
