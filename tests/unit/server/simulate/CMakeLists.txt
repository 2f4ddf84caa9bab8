clicker_add_test(NAME simulate_unit_test
  SOURCES
    cleanup_judge_test.cpp
    network_options_test.cpp
    page_answers_test.cpp
    simulation_config_test.cpp
  LIBS clicker::server_core SQLiteCpp)
