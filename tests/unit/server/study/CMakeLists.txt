target_sources(server_tests PRIVATE
  design_test.cpp
  launch_check_test.cpp
  page_words_test.cpp
  requirements_test.cpp
  params_pool_test.cpp
  resolver_test.cpp
  study_check_test.cpp
  study_test.cpp
  unknown_keys_test.cpp)
