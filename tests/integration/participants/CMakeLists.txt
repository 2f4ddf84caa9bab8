clicker_add_test(NAME participants_integration_test
  SOURCES concurrent_start_test.cpp page_support_test.cpp
  LIBS clicker_test_support SQLiteCpp
  LABELS integration)
add_dependencies(participants_integration_test clicker)
