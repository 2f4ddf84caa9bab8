# server/session: training sessions (the step loop and its timing).
target_sources(clicker_server_core PRIVATE
  asio_scheduler.cpp
  clock.cpp
  feedback_window.cpp
  lateness_histogram.cpp
  session_host.cpp
  session_registry.cpp
  session_rows.cpp
  session_store.cpp
  step_clock.cpp
  training_session.cpp
  virtual_scheduler.cpp
  virtual_writes.cpp
)
