clicker_add_test(NAME net_integration_test
  SOURCES
    no_delay_test.cpp
  LIBS clicker_test_support
  LABELS integration)
add_dependencies(net_integration_test clicker)
