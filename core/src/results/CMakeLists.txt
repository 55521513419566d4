target_sources(mrpb_core PRIVATE machine_info.cpp metric_fields.cpp ompl_export.cpp progress.cpp
  record_codec.cpp results_db.cpp run_output.cpp sqlite_db.cpp suite.cpp sweep_design.cpp)
