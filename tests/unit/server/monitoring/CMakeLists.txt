clicker_add_test(NAME monitoring_unit_test
  SOURCES
    prometheus_text_test.cpp
  LIBS clicker::server_core SQLiteCpp)
