target_sources(server_tests PRIVATE
  client_address_test.cpp
  cookies_test.cpp
  static_files_test.cpp
  study_files_test.cpp)
