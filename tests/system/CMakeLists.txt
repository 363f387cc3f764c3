femservo_add_test(NAME launch_test LABEL system TIMEOUT 180
  SOURCES launch_test.cc
  LIBS femservo::test_harness)
add_dependencies(launch_test femservo femservo_relay femservo_controller)
