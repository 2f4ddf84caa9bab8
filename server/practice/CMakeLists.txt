# Practice phases (Raza et al.): the server holds the Sokoban game, stores
# every move and answer, and ends the phase through the TrainingGateway.
target_sources(clicker_server_core PRIVATE
  control_practice.cpp
  feedback_practice.cpp
  practice_block.cpp
  practice_routes.cpp
  practice_service.cpp
  practice_store.cpp
  request_budget.cpp
  sokoban_json.cpp)
