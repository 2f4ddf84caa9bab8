# server/export: CSV writing and the study export (files, codebook).
target_sources(clicker_server_core PRIVATE
  block_context.cpp
  block_summary.cpp
  blocks_file.cpp
  csv.cpp
  events_file.cpp
  export_files.cpp
  money.cpp
  participants_file.cpp
  payments_file.cpp
  query_rows.cpp
  responses_file.cpp
  steps_file.cpp
  study_export.cpp
  study_targets.cpp
  survey_items.cpp
  table_export.cpp
  training_blocks.cpp
)
