# server/net: listener, HTTP and WebSocket connections.
target_sources(clicker_server_core PRIVATE
  connection_table.cpp
  health.cpp
  http_session.cpp
  listener.cpp
  open_files.cpp
  participant_rates.cpp
  websocket_session.cpp
)
