target_sources(learner_tests PRIVATE
  cleanup_world_test.cpp
  environments_test.cpp
  state_space_test.cpp)
