target_sources(mrpb_core PRIVATE distance_field.cpp map_io.cpp pgm.cpp)
# The 1-D distance transform is the planners' one (plugins/common, header-only, nothing to link).
target_include_directories(mrpb_core PRIVATE ${PROJECT_SOURCE_DIR}/plugins/common/include)
