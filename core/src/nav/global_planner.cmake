# The global planner (Konolige's gradient method, as ROS global_planner): included by this
# folder's CMakeLists.txt.
target_sources(mrpb_nav PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/global_planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/global_planner_path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/global_planner_wavefront.cpp)
