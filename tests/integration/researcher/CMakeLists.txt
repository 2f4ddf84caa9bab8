target_sources(integration_tests PRIVATE
  dashboard_api_test.cpp
  preview_test.cpp
  researcher_routes_test.cpp)
