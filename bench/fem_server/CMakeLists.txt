if(TARGET femservo_fem_server)
  femservo_add_bench(NAME fem_server_bench SOURCES fem_server_bench.cc
    LIBS femservo::fem_server_core)
  add_dependencies(fem_server_bench femservo_fem_server)
endif()
