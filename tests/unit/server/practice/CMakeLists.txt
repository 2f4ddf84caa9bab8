target_sources(server_tests PRIVATE
  practice_block_test.cpp
  practice_rules_test.cpp
  practice_service_test.cpp)
