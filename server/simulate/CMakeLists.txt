# server/simulate: clicker simulate (simulated participants, in virtual time or
# in real time against a running server).
target_sources(clicker_server_core PRIVATE
  api_response.cpp
  chase_judge.cpp
  cleanup_judge.cpp
  control_player.cpp
  http_exchange.cpp
  in_process_api.cpp
  in_process_transport.cpp
  judge_cache.cpp
  fixed_number.cpp
  learner_table.cpp
  load_stats.cpp
  metrics_table.cpp
  network_simulation.cpp
  network_transport.cpp
  page_answers.cpp
  paper_comparison.cpp
  population_json.cpp
  practice_driver.cpp
  simulated_page.cpp
  simulated_participant.cpp
  simulation.cpp
  simulation_config.cpp
  sokoban_judge.cpp
  ws_training_link.cpp
)
