target_sources(mrpb_core PRIVATE map_io.cpp pgm.cpp)
