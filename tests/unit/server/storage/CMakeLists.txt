target_sources(server_tests PRIVATE
  backup_test.cpp
  database_lock_test.cpp
  file_owner_test.cpp
  migrations_test.cpp
  writer_test.cpp)
