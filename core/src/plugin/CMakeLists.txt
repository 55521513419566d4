target_sources(mrpb_core PRIVATE plugin_loader.cpp planner_instance.cpp)
