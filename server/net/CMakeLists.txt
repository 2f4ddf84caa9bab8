# server/net: listener, HTTP and WebSocket connections.
target_sources(clicker_server_core PRIVATE
  http_session.cpp
  listener.cpp
  websocket_session.cpp
)
