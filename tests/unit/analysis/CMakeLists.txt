mrpb_add_test(mrpb_analysis_tests SOURCES statistics_test.cpp labels_test.cpp paired_test.cpp
  family_summary_test.cpp results_reader_test.cpp LIBS nlohmann_json::nlohmann_json
  LAYERS mrpb::analysis)
