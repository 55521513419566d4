# The paper's claims and tables, checked against a results database.
mrpb_add_layer(reproduce SOURCES claims.cpp paper_tables.cpp PUBLIC mrpb::analysis
  PRIVATE SQLite::SQLite3)
