target_sources(server_tests PRIVATE
  prometheus_text_test.cpp)
