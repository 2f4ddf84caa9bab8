clicker_add_test(NAME net_unit_test
  SOURCES
    connection_table_test.cpp
    limits_test.cpp
  LIBS clicker::server_core)
