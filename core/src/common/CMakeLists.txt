target_sources(mrpb_core PRIVATE version.cpp atomic_file.cpp)
