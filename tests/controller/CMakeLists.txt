femservo_add_test(NAME controller_process_test LABEL controller TIMEOUT 120
  SOURCES controller_process_test.cc
  LIBS femservo::test_harness)
add_dependencies(controller_process_test femservo_controller)
