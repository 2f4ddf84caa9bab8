# server/simulate: clicker simulate (simulated participants in virtual time).
target_sources(clicker_server_core PRIVATE
  chase_judge.cpp
  cleanup_judge.cpp
  control_player.cpp
  in_process_api.cpp
  judge_cache.cpp
  learner_table.cpp
  metrics_table.cpp
  page_answers.cpp
  practice_driver.cpp
  simulated_page.cpp
  simulated_participant.cpp
  simulation.cpp
  simulation_config.cpp
  sokoban_judge.cpp
)
