# server/study: study definitions (format, design, resolution of a participant's flow).
target_sources(clicker_server_core PRIVATE
  design.cpp
  flow_resolver.cpp
  phase_kind.cpp
  rich_text.cpp
  study.cpp
  study_summary.cpp
  substitution.cpp
)
