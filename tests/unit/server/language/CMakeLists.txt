target_sources(server_tests PRIVATE
  deflated_text_test.cpp
  language_gateway_test.cpp)
