# server/export: CSV export.
target_sources(clicker_server_core PRIVATE
  csv.cpp
  table_export.cpp
)
