target_sources(server_tests PRIVATE
  formula_switches_test.cpp)
