target_sources(server_tests PRIVATE
  completion_target_test.cpp
  identity_test.cpp)
