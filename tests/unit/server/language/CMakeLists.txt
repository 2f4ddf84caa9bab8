target_sources(server_tests PRIVATE
  language_gateway_test.cpp)
