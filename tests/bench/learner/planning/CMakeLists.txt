clicker_add_benchmark(NAME bench_planning
  SOURCES precompute_bench.cpp
  LIBS clicker::learner)
