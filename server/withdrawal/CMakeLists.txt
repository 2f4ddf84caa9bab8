# server/withdrawal: deleting a withdrawn participant's research data, and unlinking panel ids.
target_sources(clicker_server_core PRIVATE
  participant_erasure.cpp
  panel_id_unlinking.cpp
  withdrawal_request.cpp
)
