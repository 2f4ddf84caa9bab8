# server/study: study definitions.
target_sources(clicker_server_core PRIVATE
  study.cpp
)
