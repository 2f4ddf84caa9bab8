clicker_add_test(NAME flow_unit_test
  SOURCES design_test.cpp assignment_test.cpp resolver_test.cpp study_check_test.cpp submission_test.cpp
          flow_engine_test.cpp
  LIBS clicker::server_core SQLiteCpp)
