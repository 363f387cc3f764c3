# Built only when the fem_server component is part of the build.
if(TARGET femservo::fem)
  femservo_add_bench(NAME fem_step_bench SOURCES fem_step_bench.cc
    LIBS femservo::fem femservo::fem_mesh benchmark::benchmark)
endif()
