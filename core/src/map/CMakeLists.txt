target_sources(mrpb_core PRIVATE distance_field.cpp map_io.cpp pgm.cpp)
