# server/language: the dogs' command-language models between the study engine and live training.
target_sources(clicker_server_core PRIVATE
  deflated_text.cpp
  dog_models.cpp
  language_check.cpp
  language_gateway.cpp
)
