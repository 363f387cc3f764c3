# Built only when the fem_server component is part of the build.
if(TARGET femservo::fem_tracking)
  femservo_add_bench(NAME fem_tracking_bench SOURCES fem_tracking_bench.cc
    LIBS femservo::fem_tracking femservo::fem_mesh)
endif()
