femservo_add_bench(NAME fem_tracking_bench SOURCES fem_tracking_bench.cc
  LIBS femservo::fem_tracking femservo::fem_mesh)
