# server/api: the participant HTTP API.
target_sources(clicker_server_core PRIVATE
  participant_routes.cpp
)
