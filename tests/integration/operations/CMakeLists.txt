# Running a study in production: backups under load, what `clicker serve`
# refuses to start on, /metrics on its own address, `clicker check --launch`;
# real `clicker serve` processes (../server_process.*) and real SQLite files.
clicker_add_test(NAME operations_integration_test
  SOURCES
    backup_under_load_test.cpp
    launch_check_command_test.cpp
    metrics_test.cpp
    serve_refusals_test.cpp
  LIBS clicker_test_support SQLiteCpp nlohmann_json::nlohmann_json
  LABELS integration)
target_include_directories(operations_integration_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/server/export)
add_dependencies(operations_integration_test clicker)
