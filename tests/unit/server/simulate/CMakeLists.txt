target_sources(server_tests PRIVATE
  chase_judge_test.cpp
  cleanup_judge_test.cpp
  control_player_test.cpp
  metrics_table_test.cpp
  network_options_test.cpp
  page_answers_test.cpp
  simulation_config_test.cpp
  sokoban_judge_test.cpp)
