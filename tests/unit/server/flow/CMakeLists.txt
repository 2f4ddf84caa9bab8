target_sources(server_tests PRIVATE
  assignment_test.cpp
  bonuses_test.cpp
  flow_engine_test.cpp
  participant_registry_test.cpp
  start_limiter_test.cpp
  submission_test.cpp)
