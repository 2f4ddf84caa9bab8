clicker_add_test(NAME study_unit_test
  SOURCES
    launch_check_test.cpp
    page_words_test.cpp
    unknown_keys_test.cpp
  LIBS clicker::server_core)
