# server/phases: one file per phase type of the study format (check, view,
# submission, rows, simulated answer), and the catalog that lists them.
target_sources(clicker_server_core PRIVATE
  block_check.cpp
  colour_plates.cpp
  colour_vision.cpp
  completion.cpp
  consent.cpp
  device_facts.cpp
  instructions.cpp
  plate_digits.cpp
  plate_reader.cpp
  practice.cpp
  prompt.cpp
  simulated_text.cpp
  standard_catalog.cpp
  survey.cpp
  survey_rules.cpp
  training.cpp
  wording.cpp
)
