# learner/bandit: contextual learners for the chase task (state = observation).
target_sources(clicker_learner PRIVATE
  argmax.cpp
  contextual_sabl.cpp
  isabl.cpp
  numeric_baseline.cpp)
