# Map files (PGM + YAML) and distance fields.
mrpb_add_layer(map SOURCES distance_field.cpp map_io.cpp pgm.cpp PUBLIC mrpb::common
  PRIVATE yaml-cpp)
