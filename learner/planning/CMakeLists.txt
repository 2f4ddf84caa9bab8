# learner/planning: exact planners over a Cleanup state space.
target_sources(clicker_learner PRIVATE
  exact_planner.cpp
  exact_task_policy.cpp
  mdp.cpp
  reverse_graph.cpp
  value_iteration.cpp)
