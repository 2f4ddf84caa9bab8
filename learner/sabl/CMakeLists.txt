# learner/sabl: goal-directed SABL over task policies x feedback strategies.
target_sources(clicker_learner PRIVATE
  strategy_set.cpp
  goal_sabl.cpp)
