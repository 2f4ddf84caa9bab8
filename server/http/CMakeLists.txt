# server/http: HTTP routes, static files and responses.
target_sources(clicker_server_core PRIVATE
  client_address.cpp
  cookies.cpp
  file_response.cpp
  origin.cpp
  responses.cpp
  route_table.cpp
  router.cpp
  static_files.cpp
  study_files.cpp
)
