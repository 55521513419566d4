mrpb_add_test(mrpb_ompl_export_tests SOURCES ompl_export_test.cpp LIBS SQLite::SQLite3
  LAYERS mrpb::results)
