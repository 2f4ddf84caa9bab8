target_sources(learner_tests PRIVATE
  layout_test.cpp
  practice_test.cpp
  raza_layout_test.cpp
  scoring_test.cpp
  world_test.cpp)
