target_sources(mrpb_core PRIVATE version.cpp)
