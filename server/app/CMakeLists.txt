# server/app: the clicker subcommands.
target_sources(clicker_server_core PRIVATE
  admin_command.cpp
  admin_rights.cpp
  backup_command.cpp
  check_command.cpp
  commands.cpp
  resource_paths.cpp
  serve_command.cpp
  export_command.cpp
  folder_name.cpp
  password_prompt.cpp
  researcher_call.cpp
  health_command.cpp
  replay_burlap_command.cpp
  simulate_command.cpp
  fit_trainers_command.cpp
)
