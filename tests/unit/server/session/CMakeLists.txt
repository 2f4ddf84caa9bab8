clicker_add_test(NAME session_unit_test
  SOURCES
    block_check_test.cpp
    domains_test.cpp
    step_arithmetic_test.cpp
    training_session_test.cpp
    tutorial_and_finish_test.cpp
    tutorial_script_test.cpp
    virtual_scheduler_test.cpp
  LIBS clicker::server_core SQLiteCpp)
