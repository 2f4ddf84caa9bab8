clicker_add_test(NAME practice_unit_test
  SOURCES practice_rules_test.cpp practice_block_test.cpp practice_service_test.cpp practice_check_test.cpp
  LIBS clicker::server_core SQLiteCpp
  LABELS unit)
