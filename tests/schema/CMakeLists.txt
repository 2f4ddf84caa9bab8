# docs/study.schema.json validated against every study of the repository, and
# refusing the mistakes `clicker check` refuses (python3-jsonschema, Debian).
add_test(NAME study_schema COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_schema_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(study_schema PROPERTIES LABELS unit)
