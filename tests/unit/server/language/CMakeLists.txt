clicker_add_test(NAME language_unit_test
  SOURCES language_gateway_test.cpp
  LIBS clicker::server_core clicker::learner SQLiteCpp)
