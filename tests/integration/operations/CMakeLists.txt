# Running a study in production: backups under load, what `clicker serve`
# refuses to start on, /metrics on its own address, `clicker check --launch`;
# real `clicker serve` processes (../server_process.*) and real SQLite files.
target_sources(integration_tests PRIVATE
  backup_under_load_test.cpp
  launch_check_command_test.cpp
  metrics_test.cpp
  serve_refusals_test.cpp)
