# Results: the database (and the SQLite wrapper every reader and writer uses), the record codec,
# an episode's run output, the metric registry, the machine description and the OMPL export.
mrpb_add_layer(results SOURCES machine_info.cpp metric_fields.cpp ompl_export.cpp record_codec.cpp
  results_db.cpp run_output.cpp sqlite_db.cpp
  PUBLIC mrpb::episode
  PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads)
