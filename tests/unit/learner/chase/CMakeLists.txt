clicker_add_test(NAME learner_chase_test
  SOURCES chase_task_test.cpp
  LIBS clicker::learner)
