clicker_add_test(NAME researcher_integration_test
  SOURCES
    researcher_routes_test.cpp
    dashboard_api_test.cpp
  LIBS clicker_test_support SQLiteCpp
  LABELS integration)
add_dependencies(researcher_integration_test clicker)
