add_subdirectory(learner)
add_subdirectory(server)
