# learner/baselines: tabular TAMER (with delay credit assignment) and COACH.
target_sources(clicker_learner PRIVATE
  credit.cpp
  tamer.cpp
  coach.cpp)
