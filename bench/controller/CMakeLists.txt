if(TARGET femservo_closed_loop)
  femservo_add_bench(NAME controller_bench SOURCES controller_bench.cc
    LIBS femservo::closed_loop)
  femservo_add_bench(NAME scenario_grid_bench SOURCES scenario_grid_bench.cc
    LIBS femservo::closed_loop)
endif()
