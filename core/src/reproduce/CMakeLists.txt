target_sources(mrpb_core PRIVATE claims.cpp paper_tables.cpp)
