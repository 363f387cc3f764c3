# Built only when the perception component and its LCM adapters are part of the build.
if(TARGET femservo::perception_lcm)
  femservo_add_bench(NAME perception_bench SOURCES perception_bench.cc LIBS femservo::perception_lcm)
endif()
