target_sources(server_tests PRIVATE
  csv_test.cpp
  export_files_test.cpp
  export_fixture.cpp
  export_rules_test.cpp
  money_test.cpp)
