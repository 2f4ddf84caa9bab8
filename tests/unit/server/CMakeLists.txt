clicker_add_test(NAME server_unit_test
  SOURCES
    command_line_test.cpp
    client_message_test.cpp
    csv_test.cpp
    migrations_test.cpp
    static_files_test.cpp
    study_test.cpp
    writer_test.cpp
  LIBS clicker::server_core SQLiteCpp)

# Each server area may keep its own unit tests in a subfolder.
foreach(area api export flow language monitoring participants practice session storage study training protocol researcher metrics simulate)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
