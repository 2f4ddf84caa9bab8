target_sources(server_tests PRIVATE
  design_test.cpp
  resolver_test.cpp
  study_check_test.cpp
  study_test.cpp)
