clicker_add_benchmark(NAME server_export_bench
  SOURCES export_bench.cpp
  LIBS clicker::server_core SQLiteCpp)

clicker_add_benchmark(NAME bench_writer
  SOURCES writer_bench.cpp
  LIBS clicker::server_core SQLiteCpp)
