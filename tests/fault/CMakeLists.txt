# The fault-and-abuse suite (docs/SECURITY.md): one test file per finding of
# the hardening issue, each starting a real `clicker serve` on loopback with
# its own database, reproducing the attack or the fault, and asserting the
# property that must hold while it lasts. CTest label `fault`; run by
# scripts/test.sh with the rest. To add a finding: a <finding>_test.cpp
# here, listed below; fault_support.* holds the attacker's tools (sockets
# from any 127.x address, the server's CPU time, a /healthz probe), and
# tests/integration/server_process.* starts servers (with an open-file limit
# when asked). CLICKER_SERVE_BINARY=<another clicker> runs the suite against
# another build, e.g. the audited commit's, to see each test fail there.
add_library(clicker_fault_support STATIC fault_support.cpp)
target_link_libraries(clicker_fault_support PUBLIC clicker_test_support PRIVATE clicker::warnings)
target_include_directories(clicker_fault_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

clicker_test_executable(NAME fault_tests SERVER COST 8 LIBS clicker_fault_support SQLiteCpp LABELS fault)
add_dependencies(fault_tests clicker)
target_sources(fault_tests PRIVATE
  fd_exhaustion_test.cpp
  low_findings_test.cpp
  participant_rate_test.cpp
  sign_in_flood_test.cpp
  slowloris_test.cpp
  start_flood_test.cpp
  storage_faults_test.cpp)
