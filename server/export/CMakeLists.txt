# server/export: CSV writing and the study export (files, codebook).
target_sources(clicker_server_core PRIVATE
  csv.cpp
  export_files.cpp
  study_export.cpp
  table_export.cpp
)
