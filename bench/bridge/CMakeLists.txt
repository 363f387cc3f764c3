# Bridge benchmarks: DIK + limiter compute per tick, 1 kHz loop jitter.
# Built only when the robot_bridge component is part of the build.
if(TARGET femservo::bridge)
  femservo_add_bench(NAME bridge_bench
    SOURCES bridge_bench.cc loop_jitter.cc
    LIBS femservo::bridge benchmark::benchmark Threads::Threads)
endif()
