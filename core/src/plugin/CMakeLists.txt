target_sources(mrpb_core PRIVATE plugin_catalog.cpp plugin_loader.cpp planner_instance.cpp planner_host.cpp planner_geometry.cpp
  param_file.cpp)
