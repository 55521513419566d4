target_sources(mrpb_core PRIVATE machine_info.cpp metric_fields.cpp progress.cpp record_codec.cpp ompl_export.cpp results_db.cpp run_output.cpp suite.cpp)
