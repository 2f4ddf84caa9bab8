clicker_add_test(NAME participants_unit_test
  SOURCES identity_test.cpp completion_target_test.cpp
  LIBS clicker::server_core SQLiteCpp)
