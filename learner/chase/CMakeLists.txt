# learner/chase: Loftin et al.'s chase task as a contextual bandit.
target_sources(clicker_learner PRIVATE
  chase_task.cpp)
