femservo_add_test(NAME bridge_process_test LABEL bridge TIMEOUT 180
  SOURCES bridge_process_test.cc
  LIBS femservo::test_harness)
add_dependencies(bridge_process_test femservo_robot_bridge)
