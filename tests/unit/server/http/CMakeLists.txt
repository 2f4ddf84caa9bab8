target_sources(server_tests PRIVATE
  cookies_test.cpp
  static_files_test.cpp
  study_files_test.cpp)
