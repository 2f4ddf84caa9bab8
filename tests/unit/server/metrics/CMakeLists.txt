clicker_add_test(NAME metrics_unit_test
  SOURCES
    metrics_test.cpp
  LIBS clicker::server_core)
