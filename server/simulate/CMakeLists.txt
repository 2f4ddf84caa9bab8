# server/simulate: clicker simulate (simulated participants in virtual time).
target_sources(clicker_server_core PRIVATE
  api_response.cpp
  cleanup_judge.cpp
  in_process_api.cpp
  in_process_transport.cpp
  judge_cache.cpp
  metrics_table.cpp
  page_answers.cpp
  simulated_page.cpp
  simulated_participant.cpp
  simulation.cpp
  simulation_config.cpp
)
