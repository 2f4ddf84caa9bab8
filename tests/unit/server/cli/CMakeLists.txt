target_sources(server_tests PRIVATE
  command_line_test.cpp)
