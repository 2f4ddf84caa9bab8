clicker_add_test(NAME learner_cleanup_test
  SOURCES cleanup_world_test.cpp state_space_test.cpp environments_test.cpp
  LIBS clicker::learner)
