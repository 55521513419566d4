target_sources(mrpb_core PRIVATE statistics.cpp)
