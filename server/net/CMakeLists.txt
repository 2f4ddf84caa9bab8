# server/net: listener, HTTP and WebSocket connections.
target_sources(clicker_server_core PRIVATE
  health.cpp
  http_session.cpp
  listener.cpp
  websocket_session.cpp
)
