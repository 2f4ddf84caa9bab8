target_sources(learner_tests PRIVATE
  goal_sabl_test.cpp
  logged_beliefs_test.cpp)
