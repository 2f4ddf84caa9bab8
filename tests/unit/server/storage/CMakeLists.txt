target_sources(server_tests PRIVATE
  migrations_test.cpp
  writer_test.cpp)
