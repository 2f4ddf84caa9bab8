# server/flow: the participant flow at run time (assignment, submissions, the training gateway).
target_sources(clicker_server_core PRIVATE
  assignment.cpp
  bonuses.cpp
  flow_engine.cpp
  flow_withdrawal.cpp
  participant.cpp
  participant_registry.cpp
  participant_rows.cpp
  start_limiter.cpp
  submission.cpp
)
