# server/net: listener, HTTP and WebSocket connections.
target_sources(clicker_server_core PRIVATE
  connection_table.cpp
  http_session.cpp
  listener.cpp
  log_throttle.cpp
  open_files.cpp
  participant_rates.cpp
  websocket_session.cpp
)
