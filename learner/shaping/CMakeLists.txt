# learner/shaping: Q-learning shaped by human reward (SfRA) or action
# assignment (SfAA), Raza et al.; the per-state action table the tabular
# learners share.
target_sources(clicker_learner PRIVATE
  action_table.cpp
  q_shaping.cpp)
