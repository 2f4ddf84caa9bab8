# server/researcher: the researcher area's routes (sign-in, dashboard API,
# downloads and export jobs, the guarded pages) registered into the route table.
target_sources(clicker_server_core PRIVATE
  dashboard_query.cpp
  dashboard_routes.cpp
  export_download.cpp
  export_jobs.cpp
  live_participants.cpp
  participant_list.cpp
  plot_data.cpp
  preview_routes.cpp
  private_temp_dir.cpp
  protected_files.cpp
  request_auth.cpp
  researcher_routes.cpp
  route_helpers.cpp
  study_overview.cpp
  withdrawal_routes.cpp
)
