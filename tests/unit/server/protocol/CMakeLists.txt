target_sources(server_tests PRIVATE
  client_message_test.cpp)
