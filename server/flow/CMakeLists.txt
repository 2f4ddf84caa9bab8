# server/flow: the participant flow at run time (assignment, submissions, the training gateway).
target_sources(clicker_server_core PRIVATE
  assignment.cpp
  colour_plates.cpp
  flow_engine.cpp
  plate_digits.cpp
  submission.cpp
)
