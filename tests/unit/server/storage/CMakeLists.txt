clicker_add_test(NAME storage_unit_test
  SOURCES
    backup_test.cpp
    database_lock_test.cpp
    file_owner_test.cpp
  LIBS clicker::server_core SQLiteCpp)
