# Suites run as arrays of shard tasks on a cluster: the Slurm scripts, the manifest, the status.
mrpb_add_layer(cluster SOURCES cluster_run.cpp cluster_status.cpp PUBLIC mrpb::common
  PRIVATE mrpb::results nlohmann_json::nlohmann_json)
