# The costmaps (costmap_2d semantics): static, obstacle and inflation layers over a master grid.
target_sources(mrpb_nav PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/costmap_window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/costmap_footprint.cpp
  ${CMAKE_CURRENT_LIST_DIR}/costmap_static_layer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/costmap_obstacle_layer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/costmap_inflation_layer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/costmap_layered.cpp)
# The 16-gon footprint is the planners' one (plugins/common, header-only, nothing to link), so
# that the inflated costmap and the planners' collision checks build the same polygon.
target_include_directories(mrpb_nav PRIVATE ${PROJECT_SOURCE_DIR}/plugins/common/include)
