# server/session: training sessions (the step loop and its timing).
target_sources(clicker_server_core PRIVATE
  asio_scheduler.cpp
  block_check.cpp
  clock.cpp
  feedback_window.cpp
  lateness_histogram.cpp
  id_source.cpp
  session_id.cpp
  session_registry.cpp
  state_json.cpp
  step_clock.cpp
  training_session.cpp
  tutorial_rows.cpp
  tutorial_script.cpp
  virtual_scheduler.cpp
  virtual_writes.cpp
)
