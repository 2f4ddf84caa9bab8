# learner/trainers: seeded simulated trainers for every domain.
target_sources(clicker_learner PRIVATE
  right_actions.cpp
  response_delay.cpp
  loftin_trainer.cpp
  action_assignment_trainer.cpp
  rate_distribution.cpp
  trainer_population.cpp
  population_fit.cpp)
