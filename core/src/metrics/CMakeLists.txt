# What an episode is measured by: its log, the metrics, the reference path, difficulty, and the
# statistics they and the analysis compute with.
mrpb_add_layer(metrics SOURCES difficulty.cpp episode_log.cpp episode_result.cpp metrics.cpp reference_path.cpp
  statistics.cpp PUBLIC mrpb::map mrpb::sim)
