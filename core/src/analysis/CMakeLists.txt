target_sources(mrpb_core PRIVATE analysis_json.cpp family_summary.cpp labels.cpp paired.cpp
  results_reader.cpp statistics.cpp)
