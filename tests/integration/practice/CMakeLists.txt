clicker_add_test(NAME practice_integration_test
  SOURCES practice_flow_test.cpp
  LIBS clicker_test_support SQLiteCpp
  LABELS integration)
add_dependencies(practice_integration_test clicker)
