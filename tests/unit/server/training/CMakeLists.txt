clicker_add_test(NAME training_unit_test
  SOURCES
    formula_switches_test.cpp
  LIBS clicker::server_core)
