# Browser tests: Debian chromium (/usr/bin/chromium) driven by playwright-core
# from tests/browser/node_modules (scripts/setup.sh test installs it).
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  message(WARNING "node not found: browser tests are not registered (run scripts/setup.sh test)")
  return()
endif()
# One node --test file per area; add a name here with the test file.
foreach(name
    training_page
    study_flow_training
    training_cleanup
    training_pause
    researcher_dashboard
    researcher_stats
    researcher_plots
    flow
    flow_mturk
    training_chase
    training_sokoban
    training_layout
    training_resume
    practice
    shipped_studies
    tutorial
    path_prefix
    device_requirements
    )
  add_test(NAME browser_${name}
    COMMAND ${NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/${name}.test.js)
  # Started before the quicker C++ tests (COST; shipped_studies alone takes
  # about two minutes).
  if(name STREQUAL "shipped_studies")
    set(cost 120)
  else()
    set(cost 20)
  endif()
  set_tests_properties(browser_${name} PROPERTIES
    LABELS browser
    COST ${cost}
    TIMEOUT 300
    ENVIRONMENT "CLICKER_BINARY=$<TARGET_FILE:clicker>;CLICKER_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
