clicker_add_benchmark(NAME server_export_bench
  SOURCES export_bench.cpp
  LIBS clicker::server_core SQLiteCpp)
