femservo_add_bench(NAME fem_step_bench SOURCES fem_step_bench.cc
  LIBS femservo::fem femservo::fem_mesh benchmark::benchmark)
