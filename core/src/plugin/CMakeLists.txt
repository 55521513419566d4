target_sources(mrpb_core PRIVATE plugin_catalog.cpp plugin_loader.cpp planner_instance.cpp
  param_file.cpp)
