clicker_add_test(NAME export_unit_test
  SOURCES
    export_fixture.cpp
    export_files_test.cpp
    export_rules_test.cpp
    money_test.cpp
  LIBS clicker::server_core SQLiteCpp
  LABELS unit)
