target_sources(mrpb_core PRIVATE episode_log.cpp metrics.cpp reference_path.cpp)
