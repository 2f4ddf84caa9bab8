# server/logging: log lines a flood could multiply, rate-limited.
target_sources(clicker_server_core PRIVATE
  log_throttle.cpp
)
