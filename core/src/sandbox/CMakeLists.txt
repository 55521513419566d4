# Running code in a forked worker under limits.
mrpb_add_layer(sandbox SOURCES sandbox.cpp child_processes.cpp PUBLIC mrpb::common)
