target_sources(integration_tests PRIVATE
  concurrent_start_test.cpp
  page_support_test.cpp
  withdrawal_test.cpp)
