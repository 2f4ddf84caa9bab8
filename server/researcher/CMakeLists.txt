# server/researcher: the researcher area's routes (sign-in, dashboard API,
# downloads, the guarded pages) registered into the route table.
target_sources(clicker_server_core PRIVATE
  dashboard_query.cpp
  protected_files.cpp
  request_auth.cpp
  researcher_routes.cpp
)
