# The server's unit tests: one executable; each folder mirrors the server/
# folder it tests.
clicker_test_executable(NAME server_tests SERVER LIBS clicker::server_core SQLiteCpp LABELS unit)

foreach(area auth cli export flow http language metrics monitoring net participants phases practice protocol researcher session simulate storage study training withdrawal)
  add_subdirectory(${area})
endforeach()
