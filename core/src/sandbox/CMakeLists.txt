target_sources(mrpb_core PRIVATE sandbox.cpp)
