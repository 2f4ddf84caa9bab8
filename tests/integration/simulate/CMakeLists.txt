# clicker simulate --connect: simulated participants in real time against a
# real `clicker serve` over HTTP and WebSockets.
clicker_add_test(NAME simulate_integration_test
  SOURCES
    connect_test.cpp
  LIBS clicker_test_support SQLiteCpp nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(simulate_integration_test clicker)
