target_sources(server_tests PRIVATE
  auth_test.cpp)
