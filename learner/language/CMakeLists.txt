# learner/language: the LAMBDAS command-language model (task model, IBM Model 2, weakly supervised EM).
target_sources(clicker_learner PRIVATE
  tokenizer.cpp
  task_model.cpp
  ibm2.cpp
  language_model.cpp)
target_link_libraries(clicker_learner PRIVATE nlohmann_json::nlohmann_json)
