# learner/sokoban: single-box Sokoban (Raza et al.): map, dynamics, exact
# deadlocks and optimal actions, the study's maze, feedback scoring.
target_sources(clicker_learner PRIVATE
  layout.cpp
  solver.cpp
  world.cpp
  raza_layout.cpp
  scoring.cpp
  practice.cpp)
