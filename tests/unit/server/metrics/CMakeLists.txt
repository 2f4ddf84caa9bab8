target_sources(server_tests PRIVATE
  metrics_test.cpp)
