target_sources(server_tests PRIVATE
  domains_test.cpp
  lateness_histogram_test.cpp
  session_host_test.cpp
  session_store_test.cpp
  step_arithmetic_test.cpp
  training_session_test.cpp
  tutorial_and_finish_test.cpp
  tutorial_script_test.cpp
  virtual_scheduler_test.cpp)
