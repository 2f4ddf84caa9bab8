clicker_add_test(NAME api_unit_test
  SOURCES cookies_test.cpp study_files_test.cpp
  LIBS clicker::server_core SQLiteCpp)
