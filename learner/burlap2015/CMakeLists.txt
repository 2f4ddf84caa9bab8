# learner/burlap2015: the July-2015 study's planner (SokoAMDPPlanner over BURLAP's A*), emulated.
target_sources(clicker_learner PRIVATE
  subgoal.cpp
  astar_2015.cpp
  region_graph.cpp
  amdp_planner.cpp
  plan_memo.cpp
  burlap2015_task_policy.cpp)
