clicker_add_benchmark(NAME bench_bandit
  SOURCES isabl_bench.cpp
  LIBS clicker::learner)
