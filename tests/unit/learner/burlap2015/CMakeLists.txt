target_sources(learner_tests PRIVATE
  hash_indexed_heap_test.cpp
  plan_memo_test.cpp
  planner_test.cpp)
