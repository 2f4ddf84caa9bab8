clicker_add_benchmark(NAME bench_sokoban
  SOURCES shaping_bench.cpp
  LIBS clicker::learner)
