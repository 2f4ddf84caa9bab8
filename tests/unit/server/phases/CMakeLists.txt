target_sources(server_tests PRIVATE
  block_check_test.cpp
  catalog_test.cpp
  device_facts_test.cpp
  practice_check_test.cpp)
