# learner/speed: LAMBDAS entropy and speed models.
target_sources(clicker_learner PRIVATE
  entropy.cpp
  speed_model.cpp)
