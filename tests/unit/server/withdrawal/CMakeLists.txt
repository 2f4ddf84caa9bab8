target_sources(server_tests PRIVATE
  panel_id_unlinking_test.cpp
  participant_erasure_test.cpp
  withdrawal_request_test.cpp)
