target_sources(server_tests PRIVATE
  export_jobs_test.cpp
  plot_data_test.cpp
  plot_kinds_test.cpp
  private_temp_dir_test.cpp
  sign_in_guard_test.cpp)
