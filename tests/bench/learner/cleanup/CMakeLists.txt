clicker_add_benchmark(NAME bench_cleanup
  SOURCES state_space_bench.cpp
  LIBS clicker::learner)
