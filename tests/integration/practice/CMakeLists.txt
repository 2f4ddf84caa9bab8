target_sources(integration_tests PRIVATE
  practice_flow_test.cpp)
