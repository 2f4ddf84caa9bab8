clicker_add_test(NAME learner_burlap2015_test
  SOURCES hash_indexed_heap_test.cpp planner_test.cpp plan_memo_test.cpp
  LIBS clicker::learner)
