# server/protocol: the WebSocket message protocol.
target_sources(clicker_server_core PRIVATE
  client_message.cpp
  server_message.cpp
)
