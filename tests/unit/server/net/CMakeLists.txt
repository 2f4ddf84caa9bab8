target_sources(server_tests PRIVATE
  connection_table_test.cpp
  limits_test.cpp)
