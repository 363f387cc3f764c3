femservo_add_bench(NAME perception_bench SOURCES perception_bench.cc LIBS femservo::perception_lcm)
