# Map files (PGM + YAML) and distance fields.
mrpb_add_layer(map SOURCES distance_field.cpp map_io.cpp pgm.cpp PUBLIC mrpb::common
  PRIVATE yaml-cpp)
# The 1-D distance transform is the planners' one (plugins/common, header-only, nothing to link).
target_include_directories(mrpb_map PRIVATE ${PROJECT_SOURCE_DIR}/plugins/common/include)
