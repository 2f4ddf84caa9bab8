# deploy/: the container image's recipe (built into a staging root, run with
# the Dockerfile's own commands) and the systemd and compose files. Not on
# the sanitizer build: the image ships the Release binary.
if(CLICKER_SANITIZE)
  return()
endif()
add_test(NAME deploy_image_recipe
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/image_recipe_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME deploy_files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy_files_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:clicker>)
set_tests_properties(deploy_image_recipe deploy_files PROPERTIES LABELS deploy TIMEOUT 300)
# The recipe test builds (a no-op when clicker is current) in this tree: never beside another build step.
set_tests_properties(deploy_image_recipe PROPERTIES RUN_SERIAL TRUE)
