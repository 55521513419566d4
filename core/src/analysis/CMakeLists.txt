# Reading results back: families, paired comparisons, labels, the analysis JSON.
mrpb_add_layer(analysis SOURCES analysis_json.cpp family_summary.cpp labels.cpp paired.cpp
  results_reader.cpp
  PUBLIC mrpb::results PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3)
