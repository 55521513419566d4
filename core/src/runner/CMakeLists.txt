# Running many episodes: suites, sweep designs and their progress output.
mrpb_add_layer(runner SOURCES progress.cpp suite.cpp sweep_design.cpp
  PUBLIC mrpb::results mrpb::view
  PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads)
