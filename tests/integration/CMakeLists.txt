# Integration tests: a real `clicker serve` on 127.0.0.1 (ephemeral port), a
# real SQLite file, a Beast client.
clicker_add_test(NAME integration_test
  SOURCES
    server_process.cpp
    http_test.cpp
    websocket_test.cpp
  LIBS clicker::server_core SQLiteCpp
  LABELS integration)
add_dependencies(integration_test clicker)
