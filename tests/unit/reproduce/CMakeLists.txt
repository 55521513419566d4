mrpb_add_test(mrpb_reproduce_tests SOURCES claims_test.cpp paper_tables_test.cpp
  LAYERS mrpb::reproduce)
