target_sources(mrpb_core PRIVATE episode.cpp episode_setup.cpp observation_log.cpp)
