# Suites run as arrays of shard tasks on a cluster: the Slurm scripts, the manifest, the status.
target_sources(mrpb_core PRIVATE cluster_run.cpp cluster_status.cpp)
