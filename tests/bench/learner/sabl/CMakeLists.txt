clicker_add_benchmark(NAME bench_sabl
  SOURCES goal_sabl_bench.cpp
  LIBS clicker::learner)
