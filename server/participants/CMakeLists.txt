# server/participants: identity from recruitment links, completion targets.
target_sources(clicker_server_core PRIVATE
  completion_target.cpp
  identity.cpp
  query_string.cpp
)
