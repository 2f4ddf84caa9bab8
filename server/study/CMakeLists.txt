# server/study: study definitions (format, design, resolution of a participant's flow).
target_sources(clicker_server_core PRIVATE
  checker.cpp
  design.cpp
  flow_resolver.cpp
  params_pool.cpp
  launch_check.cpp
  phase_kind.cpp
  requirements.cpp
  rich_text.cpp
  study.cpp
  study_summary.cpp
  substitution.cpp
  unknown_keys.cpp
)
