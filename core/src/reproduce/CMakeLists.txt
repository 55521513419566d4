target_sources(mrpb_core PRIVATE paper_tables.cpp)
