# server/session: training sessions.
target_sources(clicker_server_core PRIVATE
  clock.cpp
  session_id.cpp
  state_json.cpp
  training_session.cpp
)
