clicker_add_test(NAME researcher_unit_test
  SOURCES
    auth_test.cpp
    export_jobs_test.cpp
    plot_data_test.cpp
    plot_kinds_test.cpp
    private_temp_dir_test.cpp
    sign_in_guard_test.cpp
  LIBS clicker::server_core SQLiteCpp)
