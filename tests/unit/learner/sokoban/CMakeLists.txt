clicker_add_test(NAME learner_sokoban_test
  SOURCES layout_test.cpp world_test.cpp raza_layout_test.cpp scoring_test.cpp practice_test.cpp
  LIBS clicker::learner)
